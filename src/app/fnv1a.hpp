#pragma once
// FNV-1a 64 (Fowler, Noll, Vo): the study's keys of counter-based draws (study.cpp) and the
// plug-in libraries' fingerprints (plugin_library.cpp). Not a cryptographic hash: it tells
// files and keys apart, it does not authenticate them.
#include <cstddef>
#include <cstdint>

namespace aiauv::app {

class Fnv1a64 {
 public:
  void update(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i)
      hash_ = (hash_ ^ bytes[i]) * kPrime;
  }
  std::uint64_t value() const { return hash_; }

 private:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t hash_ = kOffsetBasis;
};

}  // namespace aiauv::app
