#include "pdimpact/driver/progress.hpp"

#include <cstdio>
#include <ostream>

namespace pdimpact {

void Progress::update(long step, double time, bool force,
                      const std::function<std::string()>& state) {
  const double now = timer_.seconds();
  if (!force && now - last_ < interval_) return;
  last_ = now;
  const double fraction = total_ > 0 ? static_cast<double>(step) / total_ : 1.0;
  const long ran = step - first_;
  const double eta = ran > 0 ? now * static_cast<double>(total_ - step) / ran : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "step %ld/%ld (%5.1f%%)  t = %.4e s  wall %.1f s  ETA %s%.1f s",
                step, total_, 100.0 * fraction, time, now, bound_ && step < total_ ? "<= " : "",
                eta);
  out_ << line;
  if (state) out_ << "  " << state();
  out_ << std::endl;
}

}  // namespace pdimpact
