// The n-link pendulum on a cart in Simbody, behind a plain interface: Simbody 3.7's headers do not
// compile as C++20 (ambiguous rewritten operator==), so its translation unit is C++17.
#pragma once

struct SimbodyChain;

// A Slider (the cart, along X, pushed by `force`) carrying n Pins about Z, each link's point mass
// `link` below its pivot; q and u in Simbody's relative coordinates (the cart first).
SimbodyChain* simbody_chain_create(int n, double cart_mass, double bob_mass, double link, double gravity, double force,
                                   const double* absolute_q, const double* absolute_u);
// Invalidates the positions and realizes Stage::Acceleration; returns the cart's acceleration.
double simbody_chain_accelerations(SimbodyChain* chain);
void simbody_chain_destroy(SimbodyChain* chain);
