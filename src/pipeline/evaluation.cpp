#include "pipeline/evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "util/error.h"

namespace synopsis {

Annotations read_annotations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the annotations file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, 0, std::string("not valid JSON: ") + e.what());
  }
  const auto fail = [&](const std::string& what) -> void { throw InputError(path, 0, 0, what); };
  if (!doc.is_object() || !doc.contains("clips") || !doc["clips"].is_array()) fail("expected an object with a \"clips\" array");
  Annotations out;
  if (doc.contains("tolerance")) {
    if (!doc["tolerance"].is_number() || !(doc["tolerance"].get<double>() > 0)) fail("\"tolerance\": expected seconds > 0");
    out.tolerance = doc["tolerance"].get<double>();
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const auto& c : doc["clips"]) {
    if (!c.is_object() || !c.contains("clip") || !c["clip"].is_string() || !c.contains("moments") || !c["moments"].is_array())
      fail("each clip needs \"clip\" (a path) and \"moments\" (an array)");
    AnnotatedClip clip;
    clip.clip = (folder / c["clip"].get<std::string>()).lexically_normal().string();
    clip.split = c.value("split", "development");
    clip.rule = c.value("rule", "");
    for (const auto& m : c["moments"]) {
      if (!m.is_object() || !m.contains("frame") || !m["frame"].is_number_integer() || m["frame"].get<long>() < 0)
        fail(c["clip"].get<std::string>() + ": each moment needs a \"frame\" >= 0");
      clip.moments.push_back({m["frame"].get<int>(), m.value("label", "")});
    }
    if (clip.moments.empty()) fail(c["clip"].get<std::string>() + ": no moments");
    out.clips.push_back(std::move(clip));
  }
  if (out.clips.empty()) fail("no clips");
  return out;
}

int matched_moments(const std::vector<double>& picks, const std::vector<double>& moments, double tolerance) {
  // Kuhn's augmenting paths: tiny graphs (tens of nodes), exact maximum matching.
  const double tol = tolerance + 1e-9;  // a pick exactly at the tolerance counts
  std::vector<int> owner(moments.size(), -1);
  std::function<bool(size_t, std::vector<char>&)> augment = [&](size_t p, std::vector<char>& seen) {
    for (size_t m = 0; m < moments.size(); ++m) {
      if (seen[m] || std::abs(picks[p] - moments[m]) > tol) continue;
      seen[m] = 1;
      if (owner[m] < 0 || augment(static_cast<size_t>(owner[m]), seen)) {
        owner[m] = static_cast<int>(p);
        return true;
      }
    }
    return false;
  };
  int matched = 0;
  for (size_t p = 0; p < picks.size(); ++p) {
    std::vector<char> seen(moments.size(), 0);
    if (augment(p, seen)) ++matched;
  }
  return matched;
}

double random_matched_moments(const std::vector<double>& analysis_times, const std::vector<double>& moments, int k,
                              double tolerance, int draws, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<size_t> order(analysis_times.size());
  double total = 0;
  for (int d = 0; d < draws; ++d) {
    std::iota(order.begin(), order.end(), size_t{0});
    std::vector<double> picks;
    // Partial Fisher-Yates with our own index draws: std::shuffle's output differs across
    // standard libraries, and the chance level should not.
    for (int i = 0; i < k && i < static_cast<int>(order.size()); ++i) {
      const size_t j = static_cast<size_t>(i) + rng() % (order.size() - static_cast<size_t>(i));
      std::swap(order[static_cast<size_t>(i)], order[j]);
      picks.push_back(analysis_times[order[static_cast<size_t>(i)]]);
    }
    total += matched_moments(picks, moments, tolerance);
  }
  return total / draws;
}

}  // namespace synopsis
