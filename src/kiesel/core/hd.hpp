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

// KIESEL_NOINLINE keeps a rarely taken branch (an optional law) out of the
// contact loops, where its code would stop the compiler from inlining the
// common path.
#if defined(__CUDACC__)
#define KIESEL_NOINLINE __noinline__
#else
#define KIESEL_NOINLINE __attribute__((noinline))
#endif

// KIESEL_FORCEINLINE: for the default contact model, whose evaluate the
// compiler would otherwise call out of line in the contact loops (a call
// per contact costs the dense benchmark B2 ~15 % more instructions).
#if defined(__CUDACC__)
#define KIESEL_FORCEINLINE __forceinline__
#else
#define KIESEL_FORCEINLINE inline __attribute__((always_inline))
#endif
