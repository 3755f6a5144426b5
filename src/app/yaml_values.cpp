#include "app/yaml_values.hpp"

#include "io/link_reference.hpp"

namespace aiauv::app {

VecX readGain(const io::YamlNode& gains, const std::string& key, int nv, bool positive) {
  const io::YamlNode node = gains.required(key);
  const std::vector<double> values =
      scalarOrList(node, nv, io::zetaCount(nv - 6), [&](const io::YamlNode& e, int) {
        return positive ? e.asPositiveDoubleAtMost(kMaxGain)
                        : e.asNonNegativeDoubleAtMost(kMaxGain);
      });
  return Eigen::Map<const VecX>(values.data(), nv);
}

int linkIndex(const io::YamlNode& node, const RobotModel& model) {
  std::vector<std::string> names;
  names.reserve(model.links().size());
  for (const LinkModel& l : model.links())
    names.push_back(l.name);
  return io::resolveLinkReference(node, names);
}

}  // namespace aiauv::app
