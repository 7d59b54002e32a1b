#pragma once
/// The one header a generated case includes: tensors, math, kernels, random numbers, reductions,
/// the domain and cell list, the state and nrt::run (or, with -DNRT_MPI, the MPI flavour:
/// nrt/flavour.hpp). See runtime/API.md for the contract.
#include "nrt/check.hpp"
#include "nrt/domain.hpp"
#include "nrt/flavour.hpp"
#include "nrt/half_cells.hpp"
#include "nrt/half_pairs.hpp"
#include "nrt/integrators.hpp"
#include "nrt/kernels.hpp"
#include "nrt/math.hpp"
#include "nrt/neighbours.hpp"
#include "nrt/parallel.hpp"
#include "nrt/reduce.hpp"
#include "nrt/rng.hpp"
#include "nrt/run.hpp"
#include "nrt/state.hpp"
#include "nrt/tensor.hpp"
