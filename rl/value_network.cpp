#include "rl/value_network.h"

namespace exoguard::learning {

template <class Scalar>
ValueNetwork<Scalar>::ValueNetwork(int observationSize, const std::vector<int>& hiddenSizes)
    : m_net([&] {
        std::vector<int> sizes{observationSize};
        sizes.insert(sizes.end(), hiddenSizes.begin(), hiddenSizes.end());
        sizes.push_back(1);
        return sizes;
      }()) {}

template class ValueNetwork<float>;
template class ValueNetwork<double>;

}  // namespace exoguard::learning
