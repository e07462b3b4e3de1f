// One engine alone under the portfolio's hard bound (portfolio.hpp, check_alone).
#include <chrono>

#include "pdbt/mc/portfolio.hpp"
#include "portfolio_leg.hpp"

namespace pdbt::mc {
namespace {

using Clock = std::chrono::steady_clock;

McResult abandoned(const McModel& model, const std::string& engine, const std::string& message,
                   double seconds) {
  McResult out;
  for (const auto& p : model.spec().properties->properties) {
    PropertyResult r;
    r.name = p.name;
    r.message = engine + ": " + message;
    out.properties.push_back(std::move(r));
  }
  out.stats.engine = engine;
  out.stats.stop_reason = message;
  out.stats.engines.push_back({engine, seconds, 0, false, true});
  return out;
}

}  // namespace

McResult check_alone(const McModel& model, const std::string& engine, PortfolioEngine run,
                     const Deadline& deadline, const ProgressSink& progress,
                     double abandon_after_seconds) {
  auto leg = std::make_shared<detail::LegShared>();
  leg->engine = engine;
  leg->model = detail::own_copy(model);
  if (!leg->model) return run(model, deadline, progress);  // it was built from the same spec
  leg->run = std::move(run);
  leg->deadline = deadline;
  leg->deadline.interrupt = &leg->stop;
  leg->board = std::make_shared<detail::Board>(progress);
  const auto started = Clock::now();
  std::thread thread = detail::start_leg(leg);
  detail::StopRequest stop;
  bool returned = false;
  {
    std::unique_lock<std::mutex> lock(leg->board->mutex);
    while (!leg->done) {
      const auto now = Clock::now();
      if (deadline.interrupted()) {
        leg->stop = true;
        stop.ask(now, "the interrupt");
      }
      stop.ask_at_deadline(deadline, now);
      if (stop.overdue(now, abandon_after_seconds)) break;
      leg->board->changed.wait_for(lock, std::chrono::milliseconds(50));
    }
    returned = leg->done;
  }
  leg->board->close_progress();
  if (returned) {
    thread.join();
    return std::move(leg->result);
  }
  thread.detach();  // it runs on, on what it owns (LegShared), until it returns
  return abandoned(model, engine, stop.abandoned_message(abandon_after_seconds),
                   std::chrono::duration<double>(Clock::now() - started).count());
}

}  // namespace pdbt::mc
