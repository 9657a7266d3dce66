#pragma once
// KIESEL_HD marks functions that compile for both the host and a CUDA device.
// Physics headers use it so that one source of truth drives the CPU loops and
// the CUDA kernels ("one physics, two drivers", as HOOMD-blue's evaluators).
#if defined(__CUDACC__)
#define KIESEL_HD __host__ __device__
#else
#define KIESEL_HD
#endif
#define KIESEL_HDI KIESEL_HD inline
