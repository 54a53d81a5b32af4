// exoguard reference retarget: converts the DeepMimic walking clip into reference_data/.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "config/data_paths.h"
#include "config/input_error.h"
#include "model/reference_motion.h"

namespace exoguard::cli {

Runner addReferenceCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("reference", "Convert reference sources into reference_data/");
    auto* retarget = cmd->add_subcommand("retarget", "Retarget the DeepMimic walking clip onto the model");
    cmd->require_subcommand(1);
    auto clip = std::make_shared<std::string>(dataPath("reference_data/sources/deepmimic/humanoid3d_walk.txt"));
    auto out = std::make_shared<std::string>(dataPath("reference_data/deepmimic_walk"));
    retarget->add_option("--clip", *clip, "DeepMimic motion file")->capture_default_str();
    retarget->add_option("--out", *out, "Output directory")->capture_default_str();
    return [clip, out]() {
        model::ModelConfig cfg;
        model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), cfg);
        const auto ref = model::ReferenceMotion::loadDeepMimic(*clip, sys);
        std::filesystem::create_directories(*out);
        ref.writeTable(*out + "/walk_retargeted.csv");
        const auto& r = ref.getReport();
        nlohmann::json meta;
        meta["title"] = "DeepMimic humanoid3d walking clip, retargeted onto ExoGuard's kima human";
        meta["citation"] = "Peng, Abbeel, Levine & van de Panne (2018) DeepMimic: Example-guided deep reinforcement "
                           "learning of physics-based character skills. ACM Trans. Graph. 37(4):143. "
                           "doi:10.1145/3197517.3201311";
        meta["source_file"] = "xbpeng/DeepMimic data/motions/humanoid3d_walk.txt";
        meta["licence"] = "MIT (DeepMimic); the retargeted table is derived data under the same licence";
        meta["generated_by"] = "exoguard reference retarget";
        meta["units"] = {{"time_s", "s"}, {"pelvis_*_m", "m, ground frame G (x forward, y up, z right)"},
                         {"pelvis_q*", "unit quaternion (w,x,y,z) of the pelvis in G"}, {"*_rad", "rad"}};
        meta["sign_mapping"] = {
            {"hip, shoulder, ankle, chest", "clip quaternions (local to parent, frames parallel to G at rest) fitted "
                                            "onto the model's joints with Simbody setQToFitRotation; anatomical signs "
                                            "of docs/notation.md"},
            {"knee", "knee_flexion = -clip knee angle (the clip's flexion is negative)"},
            {"elbow", "elbow_flexion = clip elbow angle"},
            {"chest", "lumbar_extension and lumbar_bending (universal) then lumbar_rotation (spine pin)"},
            {"neck", "dropped: the model's head is welded to the thorax"}};
        meta["retargeting"] = {{"leg_scale", r.leg_scale}, {"period_s", r.period}, {"stride_length_m", r.stride_length},
                               {"speed_mps", r.speed}, {"max_foot_penetration_m", r.max_penetration},
                               {"max_stance_slide_m", r.max_stance_slide}, {"max_joint_fit_residual_rad", r.max_fit_residual},
                               {"worst_fit_body", r.worst_fit_joint}};
        meta["notes"] = "Root position scaled by the leg-length ratio; root height offset so that the deepest contact "
                        "sphere over the cycle is 2.3 mm into the ground (the static standing penetration). The last "
                        "row is the first pose one stride on (the loop closure). The ankle's axial rotation and any "
                        "hip/shoulder rotation beyond the model's joints is lost: max_joint_fit_residual_rad.";
        const std::string metaPath = *out + "/walk_retargeted.meta.json";
        std::ofstream(metaPath + ".tmp") << meta.dump(2) << "\n";
        std::filesystem::rename(metaPath + ".tmp", metaPath);
        fmt::print("wrote {}/walk_retargeted.csv ({} frames, period {:.4f} s, stride {:.3f} m, {:.3f} m/s)\n", *out,
                   ref.numFrames() + 1, r.period, r.stride_length, r.speed);
        fmt::print("worst foot penetration {:.2f} mm, worst stance slide {:.1f} mm, worst joint fit residual {:.3f} rad ({})\n",
                   1e3 * r.max_penetration, 1e3 * r.max_stance_slide, r.max_fit_residual, r.worst_fit_joint);
        return 0;
    };
}

}  // namespace exoguard::cli
