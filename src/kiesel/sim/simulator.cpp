#include "kiesel/sim/simulator.hpp"
// Placeholder; the implementation lands with the CPU backend.
