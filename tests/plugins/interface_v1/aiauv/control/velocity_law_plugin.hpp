#pragma once
// include/aiauv/control/velocity_law_plugin.hpp of velocity-law plug-in interface version 1, as released (before
// VelocityLawInputs::model_stages): tests/plugins/smc_plugin.cpp built against it is a plug-in
// of version 1, which aiauv-sim still loads (tests/app/test_velocity_law_plugin.cpp).
// The plug-in interface of velocity laws (docs/extending.md): a shared library built outside
// the project exports one extern "C" function, aiauv_velocity_law_plugin_v1, that returns the
// description of its law: name, interface version, the compiler and ABI it was built with, the
// parameters it reads from the scenario's `gains` map and a factory. A scenario names the
// library with `controller: {type: plugin, library: libmylaw.so, gains: {...}}`; the loader
// (src/app/velocity_law_plugin.cpp) checks the version and the build, checks the gains against
// the declared parameters (errors at file:line:key) and calls the factory with checked values.
//
// A plug-in law is a VelocityLaw (velocity_law.hpp) like a built-in one: it declares what it
// needs (zeta_r_dot, g_hat, M_hat/n_hat), its own states and its recorded signals, and the
// closed loop calls it through the same virtual interface. The interface is C++: the library
// must be built with the compiler family, major version, standard-library ABI and Eigen version
// of aiauv-sim (the loader compares AIAUV_VELOCITY_LAW_PLUGIN_BUILD with its own).
//
// This header needs Eigen only; a plug-in links nothing of the project.
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/control/velocity_law.hpp"

namespace aiauv {

/// The version of this interface. A change of any struct below or of VelocityLaw increments it
/// (and the entry point's name: aiauv_velocity_law_plugin_v<version>).
constexpr int kVelocityLawPluginInterfaceVersion = 1;

/// The entry point's name, for dlsym.
#define AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL "aiauv_velocity_law_plugin_v1"

/// How many values a parameter has.
enum class PluginParameterSize : int {
  kScalar = 0,        ///< one number
  kPerComponent = 1,  ///< one per component of zeta, N = 6 + n (a scalar applies to all)
};

/// One parameter a plug-in reads from the scenario's `gains` map.
struct PluginParameter {
  const char* name;
  PluginParameterSize size;
  bool required;
  double default_value;  ///< used when not required and absent (every component)
  double min;            ///< every value must lie in [min, max]
  double max;
  const char* description;  ///< with units
};

/// What the library was built with; compared with aiauv-sim's own when it is loaded. What the
/// C++ interface's layout depends on must agree: the standard library and its std::string ABI,
/// Eigen's version and alignment (a VecX allocated on one side is freed on the other). The
/// compiler itself may differ (a Clang plug-in on GCC's libstdc++ works); it is recorded.
struct PluginBuildInfo {
  int interface_version;  ///< kVelocityLawPluginInterfaceVersion as the plug-in saw it
  int compiler_id;        ///< 1 GCC, 2 Clang, 0 other (recorded, not compared)
  int compiler_major;     ///< recorded, not compared
  int standard_library;   ///< 1 libstdc++, 2 libc++, 0 other
  int cxx11_abi;  ///< _GLIBCXX_USE_CXX11_ABI (std::string's layout), -1 without libstdc++
  int eigen_version;          ///< EIGEN_WORLD_VERSION * 10000 + MAJOR * 100 + MINOR
  int eigen_max_align_bytes;  ///< EIGEN_MAX_ALIGN_BYTES (16 by default, 32 or 64 with AVX)
  const char* compiler;       ///< __VERSION__, recorded in run files
};

#if defined(__clang__)
#define AIAUV_PLUGIN_COMPILER_ID 2
#define AIAUV_PLUGIN_COMPILER_MAJOR __clang_major__
#elif defined(__GNUC__)
#define AIAUV_PLUGIN_COMPILER_ID 1
#define AIAUV_PLUGIN_COMPILER_MAJOR __GNUC__
#else
#define AIAUV_PLUGIN_COMPILER_ID 0
#define AIAUV_PLUGIN_COMPILER_MAJOR 0
#endif
#if defined(_LIBCPP_VERSION)
#define AIAUV_PLUGIN_STANDARD_LIBRARY 2
#elif defined(__GLIBCXX__)
#define AIAUV_PLUGIN_STANDARD_LIBRARY 1
#else
#define AIAUV_PLUGIN_STANDARD_LIBRARY 0
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define AIAUV_PLUGIN_CXX11_ABI _GLIBCXX_USE_CXX11_ABI
#else
#define AIAUV_PLUGIN_CXX11_ABI -1
#endif
#if defined(__VERSION__)
#define AIAUV_PLUGIN_COMPILER_STRING __VERSION__
#else
#define AIAUV_PLUGIN_COMPILER_STRING "unknown"
#endif

/// The PluginBuildInfo of the translation unit that expands it, for an interface `version` (a
/// macro, not a function, so that it is evaluated by the plug-in's compiler and never shared
/// between libraries).
#define AIAUV_PLUGIN_BUILD_INFO(version)                                                        \
  ::aiauv::PluginBuildInfo {                                                                    \
    (version), AIAUV_PLUGIN_COMPILER_ID, AIAUV_PLUGIN_COMPILER_MAJOR,                           \
        AIAUV_PLUGIN_STANDARD_LIBRARY, AIAUV_PLUGIN_CXX11_ABI,                                  \
        EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 + EIGEN_MINOR_VERSION,          \
        EIGEN_MAX_ALIGN_BYTES, AIAUV_PLUGIN_COMPILER_STRING                                     \
  }
#define AIAUV_VELOCITY_LAW_PLUGIN_BUILD \
  AIAUV_PLUGIN_BUILD_INFO(::aiauv::kVelocityLawPluginInterfaceVersion)

/// The checked values of the declared parameters, in declaration order: one value for a
/// scalar, dim() values for a per-component parameter (a scalar in the scenario is repeated).
class PluginParameters {
 public:
  PluginParameters(int dim, std::vector<std::pair<std::string, VecX>> values)
      : dim_(dim), values_(std::move(values)) {}
  int dim() const { return dim_; }
  /// The values of a declared parameter; std::out_of_range for a name not declared.
  const VecX& values(const std::string& name) const {
    for (const auto& [n, v] : values_)
      if (n == name) return v;
    throw std::out_of_range("plug-in parameter '" + name + "' is not declared");
  }
  double scalar(const std::string& name) const { return values(name)[0]; }

 private:
  int dim_;
  std::vector<std::pair<std::string, VecX>> values_;
};

/// The description the entry point returns (static storage: the loader keeps the pointer as
/// long as the library is loaded).
struct VelocityLawPlugin {
  PluginBuildInfo build;  ///< AIAUV_VELOCITY_LAW_PLUGIN_BUILD
  const char* name;       ///< recorded as plugin_name; the law's own name() is its dataset tag
  const char* description;
  const PluginParameter* parameters;
  int num_parameters;
  /// Builds the law for N = dim velocities from checked parameters; the caller owns the result
  /// (deleted through VelocityLaw's virtual destructor). May throw std::exception (e.g.
  /// std::invalid_argument): the message is reported at the scenario's gains map.
  VelocityLaw* (*create)(int dim, const PluginParameters& parameters);
};

}  // namespace aiauv

/// The signature of the entry point a plug-in exports (define it with extern "C").
using AiauvVelocityLawPluginEntry = const aiauv::VelocityLawPlugin* (*)();
