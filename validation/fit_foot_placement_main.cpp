// exoguard_fit_foot_placement: fits the foot-placement references (validation/foot_placement.h) on a
// GaitTrial CSV, or on the Moore et al. (2015) trial, and writes the model JSON.
//
//   exoguard_fit_foot_placement [--moore2015 DIR | --trial FILE.csv] [--out FILE.json] [--leg-length M]
//
// Default: --moore2015 <EXOGUARD_SOURCE_DIR>/reference_data/sources/moore2015
//          --out <EXOGUARD_SOURCE_DIR>/reference_data/foot_placement_moore2015.json
// Exit 0 on success, 2 on bad input.

#include <fmt/format.h>

#include <iostream>
#include <string>

#include "validation/errors.h"
#include "validation/foot_placement.h"
#include "validation/moore2015.h"
#include "validation/winter_reference.h"

namespace ev = exoguard::validation;

int main(int argc, char** argv) {
  std::filesystem::path moore = ev::getDefaultMoore2015Dir();
  std::filesystem::path trial_file;
  std::filesystem::path out = ev::getDefaultReferenceDataDir() / "foot_placement_moore2015.json";
  double leg_length = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw ev::InputError(fmt::format("option {} needs a value", a));
        return argv[++i];
      };
      if (a == "--moore2015") moore = next();
      else if (a == "--trial") trial_file = next();
      else if (a == "--out") out = next();
      else if (a == "--leg-length") leg_length = std::stod(next());
      else if (a == "--help" || a == "-h") {
        std::cout << "usage: exoguard_fit_foot_placement [--moore2015 DIR | --trial FILE.csv] [--out FILE.json] "
                     "[--leg-length M]\n";
        return 0;
      } else {
        throw ev::InputError(fmt::format("unknown option '{}' (see --help)", a));
      }
    }
    const bool use_moore = trial_file.empty();
    const ev::GaitTrial trial = use_moore ? ev::readMoore2015Trial(moore) : ev::readGaitTrialCsv(trial_file);
    ev::FootPlacementOptions opt;
    opt.leg_length = leg_length > 0 ? leg_length : ev::calcMeanBodyPointHeight(trial, opt.body_point);
    const auto steps = ev::extractSteps(trial, opt);
    ev::FootPlacementModel m = ev::fitFootPlacement(steps, opt.leg_length, opt);
    if (use_moore) {
      m.metadata = {
          {"title", "Foot-placement references fitted on one treadmill trial of Moore et al. (2015)"},
          {"citation", "Moore JK, Hnat SK, van den Bogert AJ (2015) An elaborate data set on human gait and the "
                       "effect of mechanical perturbations. PeerJ 3:e918."},
          {"doi", "10.7717/peerj.918"},
          {"source_file", "reference_data/sources/moore2015/Moore2013_UnpertPre_data.csv (subject 15, 79.4 kg, "
                          "1.832 m; 60 s at 0.8 m/s, 100 Hz, unperturbed)"},
          {"source_origin", "VU-HMS/Tutorial-stabilizing-walking ExampleData/Moore2013/ (MIT); data CC0"},
          {"licence", "CC0 (data); fit produced by ExoGuard"},
          {"model_forms",
           {"Wang & Srinivasan (2014) form: u = mean_output + gains . (s - mean_input), per stance leg, fitted by least "
            "squares on de-meaned steps. Wang Y, Srinivasan M (2014) Stepping in the direction of the fall: the next "
            "foot placement can be predicted from current upper body state in steady-state walking. Biol Lett "
            "10:20140405. doi:10.1098/rsbl.2014.0405",
            "Hof's rule: u = XcoM + b, XcoM = p + v/omega0 at the landing, omega0 = sqrt(g/l). Hof AL (2008) The "
            "'extrapolated center of mass' concept suggests a simple control of balance in walking. Hum Mov Sci "
            "27:112-125. doi:10.1016/j.humov.2007.08.003"}},
          {"generated_by", "exoguard_fit_foot_placement (validation/fit_foot_placement_main.cpp)"},
          {"notes",
           {"The published gain matrix of Wang & Srinivasan (2014) is NOT on hand (only its abstract was reachable); "
            "these coefficients, fitted on other human data with the same model form, stand in for it.",
            "Body point: whole-body COM (the source has no pelvis marker). Stance-foot point: the source's foot "
            "marker (about 0.11 m above the floor), not the heel.",
            "Treadmill: positions and velocities are relative to the stance foot, taken at mid-stance (foot flat on the "
            "belt) and carried to the landing at the belt's velocity.",
            "Mid-stance: the middle of single support (swing-foot toe-off to its landing). Events from the vertical "
            "GRF (contact above 5 % of body weight, ends below 3 %).",
            "Leg length l for XcoM: the trial's mean COM height. residual_sd = sqrt(SS_res/(N-5)).",
            "Applied to a simulation, ExoGuard uses the gains K and predicts deviations from the simulation's own "
            "unperturbed steps; Hof's offset b is likewise taken from the simulation's own steps when it has any."}}};
    } else {
      m.metadata = {{"source_file", trial_file.string()}, {"title", trial.name},
                    {"generated_by", "exoguard_fit_foot_placement"}};
    }
    ev::writeFootPlacementModelJson(m, out);
    std::cout << fmt::format("wrote {} ({} steps, l = {:.4f} m, omega0 = {:.4f} rad/s)\n", out.string(), steps.size(),
                             m.leg_length, m.getOmega0());
    for (ev::Side s : ev::kSides) {
      const auto& f = m.getStance(s);
      std::cout << fmt::format("  {} stance: fore-aft R2 {:.3f} SD {:.2f} cm N {} | lateral R2 {:.3f} SD {:.2f} cm N {} "
                               "| Hof b = ({:.3f}, {:.3f}) m, SD ({:.2f}, {:.2f}) cm\n",
                               ev::getSideName(s), f.fore_aft.r_squared, 100 * f.fore_aft.residual_sd, f.fore_aft.n,
                               f.lateral.r_squared, 100 * f.lateral.residual_sd, f.lateral.n, f.hof.offset.x(),
                               f.hof.offset.y(), 100 * f.hof.sd.x(), 100 * f.hof.sd.y());
    }
    return 0;
  } catch (const ev::InputError& e) {
    std::cerr << "exoguard_fit_foot_placement: error: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "exoguard_fit_foot_placement: error: --leg-length: not a number\n";
    return 2;
  }
}
