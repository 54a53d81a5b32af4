// Regression tests: every training config the project ships still reads, strictly, with the code
// that reads it. `configs/{walk,recovery}*.toml` are what `exoguard train` is given; the shipped and
// resumable runs' `trained/*/train_config.toml` are what `simulate --policy`, `--resume` and the
// devices read back. A renamed or removed key, or a tightened range, would otherwise surface only
// when someone resumes a run or loads a policy.
#define BOOST_TEST_MODULE tasks_shipped_configs
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rl/ppo_config.h"
#include "tasks/recovery/recovery_task.h"
#include "tasks/walk/walk_curriculum.h"
#include "tasks/walk/walk_schedule.h"
#include "tasks/walk/walk_task.h"
#include "model/model_description.h"
#include "model/human_exo_system.h"
#include "config/input_error.h"
#include "model/reference_motion.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;
namespace fs = std::filesystem;

namespace {

const fs::path kSource(EXOGUARD_SOURCE_DIR);

enum class Kind { Walk, Recovery };

struct ShippedConfig {
    fs::path path;
    Kind kind;
};

// The walking task is built on a system with the config's exo, so that names in [env]
// pd_gain_scale are checked against the model's coordinates, as `exoguard train walk` does.
class Systems {
public:
    const model::HumanExoSystem& get(const std::string& exo) {
        auto& s = m_systems[exo];
        if (!s) {
            model::ModelConfig mc;
            mc.exo.variant = model::parseExoVariant(exo, "[env] exo");
            s = std::make_unique<model::HumanExoSystem>(
                model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
        }
        return *s;
    }

private:
    std::map<std::string, std::unique_ptr<model::HumanExoSystem>> m_systems;
};

// Reads a config as the command that takes it does; throws what that command would report.
void readLikeTheCli(const ShippedConfig& c, Systems& systems) {
    if (c.kind == Kind::Walk) {
        (void)loadPpoConfig(c.path, {"env", "curriculum", "schedule"});
        const WalkTaskConfig env = loadWalkTaskConfig(c.path.string());
        (void)loadWalkCurriculumConfig(c.path.string());
        const WalkSchedule schedule = loadWalkSchedule(c.path.string());
        const model::HumanExoSystem& sys = systems.get(env.exo);
        const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
        const WalkTask task(sys, ref, env);
        // Every stage of the schedule builds a task too (its coordinate names are checked there).
        for (const long long it : {0LL, 1000LL, 100000LL}) const WalkTask staged(sys, ref, schedule.apply(env, it));
    } else {
        (void)loadPpoConfig(c.path, {"env"});
        (void)loadRecoveryTaskConfig(c.path.string());
    }
}

std::vector<ShippedConfig> findShippedConfigs() {
    std::vector<ShippedConfig> out;
    for (const auto& e : fs::directory_iterator(kSource / "configs")) {
        if (e.path().extension() != ".toml") continue;
        const std::string name = e.path().filename().string();
        if (name.rfind("recovery", 0) == 0)
            out.push_back({e.path(), Kind::Recovery});
        else if (name.rfind("walk", 0) == 0)
            out.push_back({e.path(), Kind::Walk});  // the others (tune_*) are not training configs
    }
    for (const auto& e : fs::directory_iterator(kSource / "trained")) {
        const fs::path p = e.path() / "train_config.toml";
        if (!e.is_directory() || !fs::exists(p)) continue;
        const std::string name = e.path().filename().string();
        out.push_back({p, name.rfind("recovery-", 0) == 0 ? Kind::Recovery : Kind::Walk});
    }
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_shipped_training_config_reads_with_the_current_code) {
    const std::vector<ShippedConfig> configs = findShippedConfigs();
    int walk = 0, recovery = 0;
    for (const auto& c : configs) (c.kind == Kind::Walk ? walk : recovery)++;
    // The repository ships both kinds in both places; finding none means the search is broken.
    BOOST_TEST_REQUIRE(walk >= 10);
    BOOST_TEST_REQUIRE(recovery >= 6);
    Systems systems;
    for (const auto& c : configs) {
        BOOST_TEST_CONTEXT(fs::relative(c.path, kSource).string()) {
            BOOST_CHECK_NO_THROW(readLikeTheCli(c, systems));
        }
    }
}

// The check above can fail: the same reading of a shipped config with one misspelt key, or a gain
// scale on a joint the model does not have, throws an error that names the key.
BOOST_AUTO_TEST_CASE(a_shipped_config_with_a_bad_key_is_refused_by_the_same_reading) {
    const fs::path shipped = kSource / "configs/walk_finetune_exo_hip05.toml";
    std::ifstream in(shipped);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_TEST_REQUIRE(text.find("pd_gain_scale = { hip_flexion_l") != std::string::npos);
    test::ScratchDir dir("shipped_configs_bad_key");
    Systems systems;
    auto errorOf = [&](const std::string& name, const std::string& edited) {
        try {
            readLikeTheCli({dir.write(name, edited), Kind::Walk}, systems);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    std::string misspelt = text;
    misspelt.replace(misspelt.find("episode_seconds"), 15, "episode_second");
    BOOST_TEST(test::contains(errorOf("misspelt.toml", misspelt), "episode_second"));
    std::string noJoint = text;
    noJoint.replace(noJoint.find("pd_gain_scale = { hip_flexion_l"), 31, "pd_gain_scale = { hip_flex_l");
    BOOST_TEST(test::contains(errorOf("no_joint.toml", noJoint), "hip_flex_l"));
}
