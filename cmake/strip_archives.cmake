# CPack pre-build script: the static libraries of the package eomc without their debug
# information (as Debian's dh_strip treats static libraries: --strip-debug, deterministic), its
# copy with them staying in eomc-dbg (under lib/debug/, which this skips).
file(GLOB_RECURSE archives "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/*.a")
foreach(archive IN LISTS archives)
  if(NOT archive MATCHES "/lib/debug/")
    execute_process(COMMAND strip --strip-debug --remove-section=.comment --remove-section=.note --enable-deterministic-archives "${archive}"
                    RESULT_VARIABLE failed)
    if(failed)
      message(FATAL_ERROR "strip_archives.cmake: strip failed on ${archive}")
    endif()
  endif()
endforeach()
