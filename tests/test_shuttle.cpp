// The shuttle booster/orbiter model, all tanks empty (report Table V.A): natural frequencies,
// rigid-body modes coupled and uncoupled, both routes identical.
#include <gtest/gtest.h>

#include "modes_command.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

struct TableMode {
  double report_hz;  // Table V.A, theoretical column, all tanks empty, coupled
  double tolerance;  // relative, as achieved with the brief's reference parameters
  const char* why;
};

// The tolerances are what the brief's reference set achieves (tests/data/shuttle_empty_frequencies.md),
// not targets: the three wide ones follow parameters the brief marks assumed or ambiguous.
const TableMode kTableVA[] = {
    {23.2, 0.040, "torsional coupling: the backstrap coupling position d = 5.0 is ambiguous (AS = 4.375 gives 22.8)"},
    {105, 0.090, "lateral coupling: set by K(7) and the assumed strongback EJ (the calibrated set gives 106.5)"},
    {221, 0.005, "Booster bending"},
    {355, 0.015, "longitudinal coupling"},
    {417, 0.005, "Orbiter bending"},
    {463, 0.020, "Booster-Orbiter bending"},
    {649, 0.045, "M1 rotation: J1's exponent is garbled and S1..S4 are not printed (S = 1e7 gives 642)"},
    {659, 0.025, ""},
    {815, 0.015, ""},
    {863, 0.015, ""},
};

TEST(ShuttleEmpty, BothRoutesIdentical) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"));
  EXPECT_EQ(d.solved.coordinates.size(), 24u) << "24 dynamic coordinates";
  EXPECT_EQ(d.solved.condensed.size(), 14u) << "14 constraint coordinates condensed (eqs 25-29)";
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(ShuttleEmpty, TableVAFrequenciesAndThreeRigidBodyModes) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"));
  auto r = eomc::analyse_modes(d, 1e-10);
  EXPECT_LT(r.modes.residual, 1e-10);
  ASSERT_EQ(r.modes.zero_modes, 3) << "coupled: two translations and the pitch of the whole vehicle";
  for (size_t k = 0; k < std::size(kTableVA); ++k) {
    double f = r.modes.undamped[3 + k].frequency_hz;
    EXPECT_NEAR(f / kTableVA[k].report_hz, 1.0, kTableVA[k].tolerance)
        << "mode " << k + 1 << ": eomc " << f << " Hz, Table V.A " << kTableVA[k].report_hz << " Hz; " << kTableVA[k].why;
  }
}

TEST(ShuttleEmpty, UncoupledHasSixRigidBodyModes) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"), {{"ES", GiNaC::numeric(0)}});
  auto r = eomc::analyse_modes(d, 1e-10);
  EXPECT_EQ(r.modes.zero_modes, 6) << "Booster and Orbiter each free in two translations and pitch";
}

}  // namespace
