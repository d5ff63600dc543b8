#include "shearjam/run/RunMetadata.hpp"

#include <SuiteSparse_config.h>
#include <sundials/sundials_config.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>

#include <Eigen/Core>
#include <boost/version.hpp>

#include "shearjam/core/Version.hpp"

namespace shearjam::app {

io::Json versionsJson() {
  io::Json v = io::Json::object();
  v["shearjam"] = versionString();
  v["sundials"] = SUNDIALS_VERSION;
  v["suitesparse"] = std::to_string(SUITESPARSE_MAIN_VERSION) + "." + std::to_string(SUITESPARSE_SUB_VERSION) +
                           "." + std::to_string(SUITESPARSE_SUBSUB_VERSION);
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                     std::to_string(EIGEN_MINOR_VERSION);
  v["boost"] = std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                     std::to_string(BOOST_VERSION % 100);
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                       "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return v;
}

std::string hostName() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

double peakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

std::string runHash(std::string_view caseText, std::string_view initialConfiguration) {
  // FNV-1a: not for security, only to tell runs apart; a NUL between the parts keeps them apart.
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&](std::string_view text) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  };
  add(caseText);
  add(std::string_view("\0", 1));
  add(initialConfiguration);
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace shearjam::app
