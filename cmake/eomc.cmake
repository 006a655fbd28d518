# eomc_add_model(NAME MODEL_FILE): regenerates generated/NAME/ from MODEL_FILE with the eomc
# command whenever the model file or the generator changes, and defines the library target
# eomc_model_NAME (the emitted solver, linking only the runtime) for applications to link.
# The generated files are committed; the emitter rewrites them only when their bytes change.
function(eomc_add_model name model_file)
  set(out_dir ${PROJECT_SOURCE_DIR}/generated/${name})
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/eomc_generate_${name}.stamp)
  file(RELATIVE_PATH model_rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${model_file})
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND $<TARGET_FILE:eomc> emit ${model_rel} -o generated/${name}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS eomc ${PROJECT_SOURCE_DIR}/${model_rel}
    BYPRODUCTS ${out_dir}/${name}.hpp ${out_dir}/${name}.cpp
    COMMENT "eomc: regenerating generated/${name} from ${model_rel}"
    VERBATIM)
  add_custom_target(eomc_generate_${name} DEPENDS ${stamp})
  add_library(eomc_model_${name} STATIC ${out_dir}/${name}.cpp)
  add_dependencies(eomc_model_${name} eomc_generate_${name})
  target_include_directories(eomc_model_${name} PUBLIC ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(eomc_model_${name} PUBLIC eomc_runtime)
endfunction()
