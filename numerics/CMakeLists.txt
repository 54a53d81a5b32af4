# exoguard::numerics — solvers with no model: the bounded optimizer (Ipopt, CMA-ES of SimTKmath),
# the fixed point (SUNDIALS KINSOL) and Floquet multipliers of a stride map.
exoguard_library(numerics
  SOURCES
    bounded_optimizer.cpp
    fixed_point.cpp
    floquet.cpp
    poincare_fit.cpp
  DEPS
    exoguard::config
    Eigen3::Eigen
    fmt::fmt
    exoguard::ipopt
    SUNDIALS::kinsol_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunmatrixdense_shared
    SimTKmath
)
