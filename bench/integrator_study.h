// ExoGuard's fast-path study: exo anchor (RigidMount vs WeldConstraint) x integrator.
#pragma once

namespace exoguard::bench {

/// Accuracy against a tight RK-Merson reference (2 s standing with a push), stability (10 s of
/// the squat), speed; prints a table or JSON. Returns 0.
int runIntegratorStudy(bool json, int rounds);

}  // namespace exoguard::bench
