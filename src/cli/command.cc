#include "cli/command.h"

#include "core/util/check.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace lookout::cli {

void Emit(const GlobalOptions& global, const nlohmann::json& result, const std::string& text) {
  if (global.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    std::cout << text << std::flush;
  }
}

void CheckNamingFlags(const std::function<void()>& check) {
  try {
    check();
  } catch (const Error& e) {
    const std::string message = e.what();
    const size_t end = message.find_first_of(": ");
    if (end == std::string::npos || end == 0) throw;
    std::string flag = message.substr(0, end);
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw Error("--" + flag + message.substr(end));
  }
}

ProgressBar::ProgressBar(const GlobalOptions& global, std::string label)
    : enabled_(!global.json), label_(std::move(label)) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_permille_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::Update(int64_t done, int64_t total) {
  if (!enabled_ || total <= 0) return;
  const int permille = static_cast<int>(1000 * done / total);
  // Redraw at most 200 times; on a pipe print only every 10 %.
  const bool tty = isatty(STDERR_FILENO);
  if (permille / (tty ? 5 : 100) == last_permille_ / (tty ? 5 : 100) && done != total) return;
  last_permille_ = permille;
  constexpr int kWidth = 30;
  const int filled = kWidth * permille / 1000;
  std::fprintf(stderr, "%s%s [%s%s] %lld/%lld%s", tty ? "\r" : "", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kWidth - filled, ' ').c_str(),
               static_cast<long long>(done), static_cast<long long>(total), tty ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace lookout::cli
