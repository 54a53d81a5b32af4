// Unit test of the benchmark entry points used by `exoguard bench --json`: names, units and
// finite positive values (no timing thresholds: the machine is shared).
#define BOOST_TEST_MODULE rl_bench
#include <boost/test/unit_test.hpp>

#include "rl/bench.h"

#include <cmath>

using namespace exoguard::learning;

BOOST_AUTO_TEST_CASE(bench_functions_report_named_positive_numbers) {
  const BenchResult inference = benchMlpInference(3, 2000);
  BOOST_CHECK_EQUAL(inference.name, "mlp_inference_us");
  BOOST_CHECK_EQUAL(inference.unit, "us");
  BOOST_CHECK(std::isfinite(inference.value) && inference.value > 0);
  const BenchResult update = benchPpoUpdate(Precision::kFloat, 1);
  BOOST_CHECK_EQUAL(update.name, "ppo_update_s_per_4096_samples");
  BOOST_CHECK_EQUAL(update.unit, "s");
  BOOST_CHECK(std::isfinite(update.value) && update.value > 0);
  const BenchResult updateDouble = benchPpoUpdate(Precision::kDouble, 1);
  BOOST_CHECK(std::isfinite(updateDouble.value) && updateDouble.value > 0);
  std::printf("%s (double) = %.3f s\n", updateDouble.name.c_str(), updateDouble.value);
  std::printf("%s = %.3f %s\n%s = %.3f %s\n", inference.name.c_str(), inference.value,
              inference.unit.c_str(), update.name.c_str(), update.value, update.unit.c_str());
}
