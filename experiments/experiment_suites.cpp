#include "experiments/experiment_suites.h"

#include "experiments/suite_support.h"

namespace exoguard::validation {

std::string getDeviceDir(const std::string& root, const std::string& sensors, const std::string& actuation) {
  return root + "/recovery-" + sensors + "-" + actuation;
}


std::vector<std::shared_ptr<const Suite>> makeExperimentSuites(const ExperimentSuiteOptions& o) {
  auto memo = std::make_shared<suite_support::RegionMemo>();
  return {suite_support::makeStabilitySuite(o, memo), suite_support::makeTimingSuite(o, memo),
          suite_support::makeTorquesSuite(o), suite_support::makeDesignSuite(o, memo),
          suite_support::makeOlderSuite(o, memo)};
}

}  // namespace exoguard::validation
