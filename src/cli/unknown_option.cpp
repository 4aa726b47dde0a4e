#include "cli/unknown_option.h"

#include <algorithm>
#include <vector>

namespace synopsis::cli {

int edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::optional<std::string> unknown_option_message(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return std::nullopt;
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
    if (s->get_name() == argv[1]) sub = s;
  if (sub == nullptr) return std::nullopt;
  std::vector<std::string> names;  // every long option, "--style"
  for (const CLI::App* a : {sub, &app})
    for (const CLI::Option* o : a->get_options())
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
  for (int i = 2; i < argc; ++i) {
    std::string word = argv[i];
    if (word.size() < 2 || word[0] != '-' || word == "--") continue;
    const size_t equals = word.find('=');
    if (equals != std::string::npos) word.resize(equals);
    if (word[1] != '-') continue;  // short flags: CLI11's own message names them
    if (std::find(names.begin(), names.end(), word) != names.end()) continue;
    std::string message = "unknown option " + word;
    std::string best;
    int best_distance = static_cast<int>(word.size());
    for (const std::string& name : names) {
      const int d = edit_distance(word, name);
      if (d < best_distance) best_distance = d, best = name;
    }
    if (!best.empty() && 3 * best_distance <= static_cast<int>(word.size()) - 2)
      message += " (did you mean " + best + "?)";
    return "synopsis " + sub->get_name() + ": " + message + "; see synopsis " + sub->get_name() + " --help";
  }
  return std::nullopt;
}

}  // namespace synopsis::cli
