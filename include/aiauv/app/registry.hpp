#pragma once
// A registry: the named entries of one family the scenario loader and runner dispatch on
// (velocity laws, integrators, task types, controller types). Each family's entries are listed
// once, in one table (src/app/*_registry.cpp); the order of the table is the order in which the
// names are listed to the user (an unknown name's error lists them all).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aiauv {

template <typename Entry>  // Entry has a std::string `name`
class Registry {
 public:
  /// family: what the entries are, for messages ("velocity law"). Names must be unique.
  Registry(std::string family, std::vector<Entry> entries)
      : family_(std::move(family)), entries_(std::move(entries)) {
    for (size_t i = 0; i < entries_.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (entries_[i].name == entries_[j].name)
          throw std::logic_error(family_ + " '" + entries_[i].name + "' registered twice");
  }

  const std::string& family() const { return family_; }
  const std::vector<Entry>& entries() const { return entries_; }
  /// The entry called name, or nullptr.
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  /// The entry called name; std::out_of_range listing the registered names otherwise.
  const Entry& at(const std::string& name) const {
    if (const Entry* e = find(name)) return *e;
    std::string list;
    for (const std::string& n : names())
      list += (list.empty() ? "'" : ", '") + n + "'";
    throw std::out_of_range("unknown " + family_ + " '" + name + "'; registered: " + list);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
      out.push_back(e.name);
    return out;
  }

 private:
  std::string family_;
  std::vector<Entry> entries_;
};

}  // namespace aiauv
