#include "identification/marker_ik.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "config/input_error.h"
#include "numerics/bounded_optimizer.h"

namespace exoguard::validation {

namespace {

/// Resolved handles: marker bodies and coordinate indices, and a scratch state at the zero pose.
struct Kinematics {
  const model::HumanExoSystem& sys;
  std::vector<const SimTK::MobilizedBody*> bodies;
  std::vector<int> coords;
  mutable SimTK::State state;

  Kinematics(const model::HumanExoSystem& system, const std::vector<ModelMarker>& markers,
             const SagittalIkOptions& options)
      : sys(system) {
    for (const auto& m : markers) {
      if (system.getHuman().findBody(m.body) < 0)
        throw InputError(fmt::format("marker '{}': body '{}' is not in the model {}", m.name, m.body,
                                     system.getHuman().file));
      if (!(m.weight >= 0) || !std::isfinite(m.weight))
        throw InputError(fmt::format("marker '{}': weight = {}: expected >= 0", m.name, m.weight));
      bodies.push_back(&system.getBody(m.body));
    }
    for (const auto& name : options.coordinates) {
      const int i = system.findCoordinate(name);
      if (i < 0) throw InputError(fmt::format("IK coordinate '{}': not a coordinate of the model", name));
      coords.push_back(i);
    }
    if (!(options.pitch_bound > 0 && options.pitch_bound < SimTK::Pi))
      throw InputError(fmt::format("IK pitch_bound = {}: expected in (0, pi)", options.pitch_bound));
    state = system.getSystem().getDefaultState();
    std::vector<double> zeros(model::HumanExoSystem::kNumActuated, 0.0);
    system.setHumanState(state, SimTK::Transform(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)),
                         zeros.data(), zeros.data());
  }

  void setPose(const double* x) const {
    const SimTK::Transform X_GP(SimTK::Rotation(x[2], SimTK::ZAxis), SimTK::Vec3(x[0], x[1], 0));
    sys.getPelvis().setQToFitTransform(state, X_GP);
    const auto& handles = sys.getCoordinates();
    for (size_t k = 0; k < coords.size(); ++k) {
      const auto& h = handles[coords[k]];
      sys.getMatter().getMobilizedBody(h.mobod).setOneQ(state, h.which, x[3 + k]);
    }
    sys.getSystem().realize(state, SimTK::Stage::Position);
  }

  Eigen::Vector2d marker(const std::vector<ModelMarker>& markers, size_t m) const {
    const SimTK::Vec3 p = bodies[m]->findStationLocationInGround(state, markers[m].p_BM);
    return {p[0], p[1]};
  }
};

std::vector<double> toVector(const SagittalPose& pose) {
  std::vector<double> x{pose.x, pose.y, pose.pitch};
  x.insert(x.end(), pose.q.begin(), pose.q.end());
  return x;
}

}  // namespace

std::vector<Eigen::Vector2d> calcSagittalMarkerPositions(const model::HumanExoSystem& system,
                                                         const std::vector<ModelMarker>& markers,
                                                         const SagittalPose& pose, const SagittalIkOptions& options) {
  const Kinematics kin(system, markers, options);
  if (pose.q.size() != options.coordinates.size())
    throw InputError(fmt::format("IK pose: {} coordinate values for {} coordinates", pose.q.size(),
                                 options.coordinates.size()));
  const auto x = toVector(pose);
  kin.setPose(x.data());
  std::vector<Eigen::Vector2d> out;
  for (size_t m = 0; m < markers.size(); ++m) out.push_back(kin.marker(markers, m));
  return out;
}

std::vector<IkFrame> solveSagittalIk(const model::HumanExoSystem& system, const std::vector<ModelMarker>& markers,
                                     const std::vector<std::vector<Eigen::Vector2d>>& frames,
                                     const SagittalPose& first_guess, const SagittalIkOptions& options) {
  const Kinematics kin(system, markers, options);
  const int n = 3 + static_cast<int>(kin.coords.size());
  if (first_guess.q.size() != kin.coords.size())
    throw InputError(fmt::format("IK first guess: {} coordinate values for {} coordinates", first_guess.q.size(),
                                 kin.coords.size()));
  OptimizationProblem problem;
  problem.n = n;
  const double inf = std::numeric_limits<double>::infinity();
  problem.lower = {-inf, -inf, -options.pitch_bound};
  problem.upper = {inf, inf, options.pitch_bound};
  problem.names = {"pelvis_x", "pelvis_y", "pelvis_pitch"};
  for (size_t k = 0; k < kin.coords.size(); ++k) {
    const auto& h = system.getCoordinates()[kin.coords[k]];
    problem.lower.push_back(h.range_low);
    problem.upper.push_back(h.range_high);
    problem.names.push_back(h.name);
  }
  OptimizerOptions opt;
  opt.tolerance = options.tolerance;
  opt.max_iterations = options.max_iterations;

  std::vector<IkFrame> out;
  std::vector<double> x = toVector(first_guess);
  for (int i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], problem.lower[i]), problem.upper[i]);
  for (size_t f = 0; f < frames.size(); ++f) {
    const auto& measured = frames[f];
    if (measured.size() != markers.size())
      throw InputError(fmt::format("IK frame {}: {} marker positions for {} markers", f, measured.size(),
                                   markers.size()));
    std::vector<size_t> present;
    double weightSum = 0;
    for (size_t m = 0; m < markers.size(); ++m)
      if (measured[m].allFinite() && markers[m].weight > 0) {
        present.push_back(m);
        weightSum += markers[m].weight;
      }
    if (2 * static_cast<int>(present.size()) < n)
      throw InputError(fmt::format("IK frame {}: {} markers present, at least {} needed for {} unknowns", f,
                                   present.size(), (n + 1) / 2, n));
    problem.x0 = x;
    problem.objective = [&](const std::vector<double>& v) {
      kin.setPose(v.data());
      double sum = 0;
      for (size_t m : present) sum += markers[m].weight * (kin.marker(markers, m) - measured[m]).squaredNorm();
      return sum;
    };
    const OptimizationResult r = minimize(problem, OptimizerKind::Ipopt, opt);
    x = r.x;
    IkFrame frame;
    frame.pose.x = x[0];
    frame.pose.y = x[1];
    frame.pose.pitch = x[2];
    frame.pose.q.assign(x.begin() + 3, x.end());
    kin.setPose(x.data());
    double sum = 0;
    for (size_t m : present) {
      const double e = (kin.marker(markers, m) - measured[m]).norm();
      sum += markers[m].weight * e * e;
      frame.max_error = std::max(frame.max_error, e);
    }
    frame.rms_error = std::sqrt(sum / weightSum);
    frame.converged = r.converged;
    frame.iterations = r.iterations;
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace exoguard::validation
