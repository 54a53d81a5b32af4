// exoguard scale: scale the human model to a subject from 2-D markers, inverse kinematics frame by
// frame (Ipopt), gait events from the heel and toe markers, the stride's joint angles against
// Winter (1991) in a report (validation/subject_scaling.h, validation/marker_ik.h; issue 10).
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/model_setup.h"
#include "config/input_error.h"
#include "validation/csv_table.h"
#include "validation/gait_metrics.h"
#include "identification/marker_ik.h"
#include "validation/report.h"
#include "identification/subject_scaling.h"
#include "validation/winter_reference.h"

namespace exoguard::cli {

namespace {
struct ScaleFlags {
    std::string markers, out = "scale_out", model_file, side = "r";
    double mass = 0, height = 0, cutoff = 6.0, event_fraction = 0.3;
    bool no_figures = false, json = false;
};

class ScaleSuite : public validation::Suite {
public:
    explicit ScaleSuite(validation::Section s) : m_s(std::move(s)) {}
    std::string getName() const override { return "scale"; }
    std::string getDescription() const override { return "subject scaling and marker IK against Winter (1991)"; }
    validation::SuiteResult run(const validation::Thresholds&) const override { return {{m_s}, {}}; }
private:
    validation::Section m_s;
};
}  // namespace

Runner addScaleCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("scale", "Scale the model to a subject from 2-D markers; IK; angles vs Winter");
    auto f = std::make_shared<ScaleFlags>();
    cmd->add_option("--markers", f->markers, "Marker CSV (frame, time_s, <marker>_x_m, <marker>_y_m)")->required();
    cmd->add_option("--mass", f->mass, "Subject body mass [kg]")->required();
    cmd->add_option("--height", f->height, "Subject height [m]")->required();
    cmd->add_option("--out", f->out, "Output directory")->capture_default_str();
    cmd->add_option("--model", f->model_file, "Human description to scale; default: the kima port");
    cmd->add_option("--side", f->side, "Leg the markers are on: r or l")->capture_default_str();
    cmd->add_option("--cutoff", f->cutoff, "Low-pass cut-off for the markers [Hz]; 0: raw")->capture_default_str();
    cmd->add_option("--event-fraction", f->event_fraction,
                    "Heel strike / toe-off when the heel / toe speed crosses this fraction of the walking speed")
        ->capture_default_str();
    cmd->add_flag("--no-figures", f->no_figures, "Skip gnuplot figures");
    cmd->add_flag("--json", f->json, "Print the summary as JSON");
    return [f]() {
        checkOutputDirectory("--out", f->out);
        namespace v = validation;
        const std::string baseFile = humanDescriptionFile(f->model_file);
        const auto base = model::loadHumanDescription(baseFile);
        v::MarkerTrial trial = v::readMarkerCsv(f->markers);
        v::lowPassFilterMarkers(trial, f->cutoff);
        const v::SagittalSubject subject = v::fitSagittalMarkerSet(base, trial, f->mass, f->height, f->side,
                                                                  base.name + "_scaled");
        std::filesystem::create_directories(f->out);
        const std::string modelPath = (std::filesystem::path(f->out) / "model.toml").string();
        v::writeHumanDescription(subject.human, modelPath,
            fmt::format("{} scaled by exoguard scale --markers {} --mass {} --height {}\n"
                        "thigh x{:.4f}, shank x{:.4f}, foot x{:.4f} (from the markers), other segments x{:.4f} (height),\n"
                        "masses x{:.4f} (body mass). Use it with --model {}.",
                        baseFile, f->markers, f->mass, f->height, subject.factors.segment.at("thigh_" + f->side),
                        subject.factors.segment.at("shank_" + f->side), subject.factors.segment.at("foot_" + f->side),
                        subject.factors.other, f->mass / base.totalMass(), modelPath));
        // The scaled model as --model loads it.
        model::HumanExoSystem sys(model::loadHumanDescription(modelPath), model::ModelConfig{});

        const int n = trial.getNumFrames();
        std::vector<std::vector<Eigen::Vector2d>> frames(n);
        for (int i = 0; i < n; ++i)
            for (const auto& p : trial.positions) frames[i].push_back(p.col(i));
        v::SagittalIkOptions ik;
        ik.coordinates = {"hip_flexion_" + f->side, "knee_flexion_" + f->side, "ankle_dorsiflexion_" + f->side};
        v::SagittalPose guess;
        const int ih = trial.findMarker("hip");
        const auto& hipMarker = subject.markers[ih].p_BM;
        guess.x = trial.positions[ih](0, 0) - hipMarker[0];
        guess.y = trial.positions[ih](1, 0) - hipMarker[1];
        guess.q = {0.2, 0.3, 0.0};
        const auto solved = v::solveSagittalIk(sys, subject.markers, frames, guess, ik);

        // Angles, events, strides, curves.
        Eigen::VectorXd hip(n), knee(n), ankle(n), rms(n);
        int notConverged = 0;
        for (int i = 0; i < n; ++i) {
            hip(i) = solved[i].pose.q[0];
            knee(i) = solved[i].pose.q[1];
            ankle(i) = solved[i].pose.q[2];
            rms(i) = solved[i].rms_error;
            notConverged += solved[i].converged ? 0 : 1;
        }
        {
            std::vector<double> t(trial.time.data(), trial.time.data() + n);
            std::vector<double> px, py, pp, h, k, a, e, me;
            for (const auto& s : solved) {
                px.push_back(s.pose.x); py.push_back(s.pose.y); pp.push_back(s.pose.pitch);
                h.push_back(s.pose.q[0]); k.push_back(s.pose.q[1]); a.push_back(s.pose.q[2]);
                e.push_back(s.rms_error); me.push_back(s.max_error);
            }
            v::writeCsv(std::filesystem::path(f->out) / "ik.csv",
                        {"time_s", "pelvis_x_m", "pelvis_y_m", "pelvis_pitch_rad", ik.coordinates[0] + "_rad",
                         ik.coordinates[1] + "_rad", ik.coordinates[2] + "_rad", "marker_rms_m", "marker_max_m"},
                        {t, px, py, pp, h, k, a, e, me}, {{"markers", f->markers}, {"model", modelPath}});
        }
        const v::Side side = f->side == "r" ? v::Side::Right : v::Side::Left;
        const v::FootEvents events = v::detectMarkerGaitEvents(trial, "heel", "toe", f->event_fraction);
        const auto strides = v::segmentStrides(events, side);
        const auto winter = v::loadWinterReference(v::getDefaultReferenceDataDir() / "winter1991_normal_cadence.csv");

        nlohmann::json j;
        j["markers"] = f->markers;
        j["model"] = modelPath;
        j["mass_kg"] = f->mass;
        j["height_m"] = f->height;
        j["model_height_m"] = subject.model_height;
        j["cutoff_hz"] = f->cutoff;
        j["segment_lengths_m"] = {{"thigh", subject.thigh_length}, {"shank", subject.shank_length},
                                  {"foot_heel_toe", subject.foot_length}, {"rib_cage_above_hip", subject.trunk_marker_height}};
        j["scale_factors"] = subject.factors.segment;
        j["scale_factors"]["other"] = subject.factors.other;
        j["ik"] = {{"frames", n}, {"not_converged", notConverged}, {"marker_rms_mean_m", rms.mean()},
                   {"marker_rms_max_m", rms.maxCoeff()}};
        j["events"] = {{"heel_strike_s", events.heel_strike}, {"toe_off_s", events.toe_off}};
        j["strides"] = nlohmann::json::array();
        for (const auto& s : strides)
            j["strides"].push_back({{"heel_strike_s", s.t_heel_strike}, {"toe_off_s", s.t_toe_off},
                                    {"next_heel_strike_s", s.t_next_heel_strike}, {"duration_s", s.getDuration()},
                                    {"stance_percent", s.getStancePercent()}});

        v::Section sec;
        sec.id = "scale";
        sec.title = "Subject scaling and marker IK: " + f->markers;
        sec.citation = winter.citation + " Markers: Winter DA (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Table A.1.";
        sec.paragraphs.push_back(fmt::format(
            "Markers low-passed at {} Hz (2nd-order Butterworth forwards and backwards). Thigh {:.3f} m, shank {:.3f} m, "
            "heel-toe {:.3f} m from the markers; other segments x{:.3f} for a height of {} m; masses for {} kg. "
            "IK by Ipopt on {} frames: marker RMS error {:.1f} mm mean, {:.1f} mm worst; {} frames not converged.",
            f->cutoff, subject.thigh_length, subject.shank_length, subject.foot_length, subject.factors.other, f->height,
            f->mass, n, 1e3 * rms.mean(), 1e3 * rms.maxCoeff(), notConverged));
        sec.metrics.push_back({"scale.ik.marker_rms_mean", rms.mean(), "m", "IK marker RMS error, mean over frames"});
        sec.metrics.push_back({"scale.ik.marker_rms_max", rms.maxCoeff(), "m", "IK marker RMS error, worst frame"});
        sec.metrics.push_back({"scale.strides", static_cast<double>(strides.size()), "", "complete strides found"});
        if (strides.empty()) {
            sec.skipped.push_back(fmt::format("angle comparison: no complete stride (heel strikes at {} s, toe-offs at {} s)",
                                              nlohmann::json(events.heel_strike).dump(), nlohmann::json(events.toe_off).dump()));
        } else {
            const auto& st = strides.front();
            sec.paragraphs.push_back(fmt::format(
                "Stride from heel strike at {:.3f} s to {:.3f} s ({:.3f} s), toe-off at {:.3f} s ({:.1f} % stance), "
                "from the heel and toe markers' forward speed crossing {} of the walking speed. {} stride(s) found; the first is compared.",
                st.t_heel_strike, st.t_next_heel_strike, st.getDuration(), st.t_toe_off, st.getStancePercent(),
                f->event_fraction, strides.size()));
            const std::vector<std::pair<std::string, const Eigen::VectorXd*>> signals{
                {"hip_flexion", &hip}, {"knee_flexion", &knee}, {"ankle_dorsiflexion", &ankle}};
            v::Figure fig;
            fig.stem = "scale_ik_angles";
            fig.title = "IK joint angles over the stride against Winter (1991)";
            fig.caption = "Table A.1 subject (IK on the scaled model, one stride) and Winter's normal-cadence mean ± 1 SD.";
            std::string plot = "set multiplot layout 1,3\nset xlabel '% of stride'\nset ylabel 'deg'\n";
            for (const auto& [name, x] : signals) {
                const Eigen::VectorXd c = v::normalizeStride(trial.time, *x, st);
                const auto& ref = winter.getCurve(name);
                const auto cmp = v::compareCurves(c, ref.mean, ref.sd);
                const double d = 180.0 / M_PI;
                j["angles"][name] = {{"rmse_deg", d * cmp.rmse}, {"mean_offset_deg", d * cmp.mean_offset},
                                     {"rmse_offset_removed_deg", d * cmp.rmse_offset_removed}, {"pearson_r", cmp.pearson_r},
                                     {"range_deg", d * cmp.range}, {"range_winter_deg", d * cmp.range_reference},
                                     {"fraction_within_1sd", cmp.fraction_within_1sd},
                                     {"peak_max_lag_pct", cmp.peak_max_lag_pct}};
                sec.metrics.push_back({"scale." + name + ".rmse", d * cmp.rmse, "deg", "RMSE against Winter's mean"});
                sec.metrics.push_back({"scale." + name + ".offset", d * cmp.mean_offset, "deg", "mean offset (IK - Winter)"});
                sec.metrics.push_back({"scale." + name + ".rmse_offset_removed", d * cmp.rmse_offset_removed, "deg", "shape RMSE"});
                sec.metrics.push_back({"scale." + name + ".pearson_r", cmp.pearson_r, "", "correlation with Winter's mean"});
                sec.metrics.push_back({"scale." + name + ".range", d * cmp.range, "deg",
                                       fmt::format("range of motion (Winter {:.1f} deg)", d * cmp.range_reference)});
                v::DataBlock b;
                b.name = name;
                b.columns = {"pct", "ik", "winter", "winter_lo", "winter_hi"};
                std::vector<double> p, ikv, w, lo, hi;
                for (int i = 0; i < v::kCyclePoints; ++i) {
                    p.push_back(i);
                    ikv.push_back(d * c(i));
                    w.push_back(d * ref.mean(i));
                    const double sd = ref.sd.size() ? ref.sd(i) : 0.0;
                    lo.push_back(d * (ref.mean(i) - sd));
                    hi.push_back(d * (ref.mean(i) + sd));
                }
                b.values = {p, ikv, w, lo, hi};
                fig.data.push_back(b);
                plot += fmt::format("set title '{}'\nplot ${} using 1:4:5 with filledcurves lc rgb '#dddddd' title 'Winter ±1 SD', "
                                    "${} using 1:3 with lines lw 2 lc rgb '#777777' title 'Winter mean', "
                                    "${} using 1:2 with lines lw 2 lc rgb '#3355cc' title 'IK'\n",
                                    name, name, name, name);
            }
            plot += "unset multiplot";
            fig.gnuplot = plot;
            sec.figures.push_back(fig);
        }
        std::ofstream(std::filesystem::path(f->out) / "scale.json") << j.dump(2) << "\n";
        v::ValidateOptions vo;
        vo.out_dir = f->out;
        vo.title = "ExoGuard subject scaling";
        vo.motion = f->markers;
        vo.make_figures = !f->no_figures;
        std::ostringstream summary;
        const int rc = v::runValidation(vo, {std::make_shared<ScaleSuite>(sec)}, f->json ? summary : std::cout, std::cerr);
        if (f->json) std::cout << j.dump(2) << "\n";
        else std::cout << fmt::format("wrote {} (use it with --model), {}/ik.csv, scale.json, index.html\n", modelPath, f->out);
        return rc == 2 ? 2 : 0;
    };
}

}  // namespace exoguard::cli
