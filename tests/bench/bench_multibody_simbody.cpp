// The Simbody side of bench_multibody (C++17, without NDEBUG, as Debian built the library).
#include "bench_multibody_simbody.hpp"

#include <memory>
#include <vector>

#include <Simbody.h>

struct SimbodyChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;
  double q0 = 0;
};

SimbodyChain* simbody_chain_create(int n, double cart_mass, double bob_mass, double link, double gravity, double force,
                                   const double* absolute_q, const double* absolute_u) {
  using namespace SimTK;
  auto* c = new SimbodyChain;
  Force::UniformGravity(c->forces, c->matter, Vec3(0, -gravity, 0));
  Body::Rigid cart_body(MassProperties(cart_mass, Vec3(0), Inertia(0)));
  MobilizedBody::Slider cart(c->matter.Ground(), Transform(), cart_body, Transform());  // along X
  Force::MobilityConstantForce(c->forces, cart, 0, force);
  // Each link's frame at its pivot, its bob a point mass `link` below; the next pivot there.
  Body::Rigid link_body(MassProperties(bob_mass, Vec3(0, -link, 0), UnitInertia::pointMassAt(Vec3(0, -link, 0))));
  MobilizedBody parent = cart;
  for (int i = 1; i <= n; ++i) {
    MobilizedBody::Pin pin(parent, Transform(Vec3(0, i == 1 ? 0 : -link, 0)), link_body, Transform());  // about Z
    parent = pin;
  }
  c->state = c->system.realizeTopology();
  for (int i = 0; i <= n; ++i) {
    const double prev = i >= 2 ? absolute_q[i - 1] : 0, prev_rate = i >= 2 ? absolute_u[i - 1] : 0;
    c->state.updQ()[i] = i == 0 ? absolute_q[0] : absolute_q[i] - prev;
    c->state.updU()[i] = i == 0 ? absolute_u[0] : absolute_u[i] - prev_rate;
  }
  c->q0 = absolute_q[0];
  return c;
}

double simbody_chain_accelerations(SimbodyChain* c) {
  c->state.updQ()[0] = c->q0;  // invalidates Stage::Position: the whole chain is realized again
  c->system.realize(c->state, SimTK::Stage::Acceleration);
  return c->state.getUDot()[0];
}

void simbody_chain_destroy(SimbodyChain* c) { delete c; }
