#include "gaitswarm/experiment/train_progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/run_files.hpp"

namespace gaitswarm::experiment {

std::string format_minutes(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

TrainProgress::TrainProgress(std::filesystem::path progress_file)
    : file_(std::move(progress_file)), live_(::isatty(2) != 0), last_print_(Clock::now() - std::chrono::seconds(10)) {}

std::string TrainProgress::line(double evals, double budget, const std::string& best_cost, Clock::time_point now) {
  if (!first_evals_) first_evals_ = {evals, now};
  const double dt = std::chrono::duration<double>(now - first_evals_->second).count();
  if (dt > 1.0 && evals > first_evals_->first) rate_ = (evals - first_evals_->first) / dt;
  char text[256];
  std::snprintf(text, sizeof text, "evaluations %.0f/%.0f  best cost %s  %.1f eval/s  ETA %s", evals, budget,
                best_cost.empty() ? "-" : best_cost.c_str(), rate_,
                rate_ > 0 ? format_minutes((budget - evals) / rate_).c_str() : "?");
  return text;
}

void TrainProgress::poll() {
  if (Clock::now() - last_print_ < std::chrono::seconds(live_ ? 1 : 5)) return;
  last_print_ = Clock::now();
  try {
    const auto p = nlohmann::json::parse(read_file(file_));
    const std::string best = p.at("best_cost").is_null() ? "" : std::to_string(p.at("best_cost").get<double>());
    const std::string text =
        line(p.at("evaluations").get<double>(), p.at("max_evaluations").get<double>(), best, Clock::now());
    if (live_) {
      std::cerr << "\r\033[K" << text << std::flush;
    } else {
      logger("train")->info("{}", text);
    }
  } catch (const std::exception&) {
    // No exchange completed yet.
  }
}

void TrainProgress::end() {
  if (live_) std::cerr << "\n";
}

}  // namespace gaitswarm::experiment
