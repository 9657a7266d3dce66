#include "kiesel/io/results/hdf5_exit.hpp"

#include <hdf5.h>

namespace kiesel::io {

bool skip_hdf5_exit_handler() { return H5dont_atexit() >= 0; }

}  // namespace kiesel::io
