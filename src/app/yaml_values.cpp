#include "app/yaml_values.hpp"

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
  if (node.isPlainScalar()) {
    const std::string text = node.asString();
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
      const int k = node.asIntInRange(1, model.numLinks());
      return k - 1;  // 1-based position, as in robot files
    }
  }
  const std::string name = node.asNonEmptyString();
  const int i = model.findLink(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const LinkModel& l : model.links())
      names.push_back(l.name);
    const auto close = io::closestMatch(name, names);
    node.fail("unknown link '" + name + "'" + (close ? "; did you mean '" + *close + "'?" : ""));
  }
  return i;
}

}  // namespace aiauv::app
