#include "aiauv/sim/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace aiauv {

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

namespace {

/// The k-th instant of a uniform grid, computed from k (no accumulated rounding).
double gridTime(double t0, double rate_hz, long k) {
  return t0 + static_cast<double>(k) / rate_hz;
}

}  // namespace

RunResult runClosedLoop(ClosedLoop& loop, Integrator& integrator, Recorder& recorder,
                        const PlantState& initial, const RunSettings& settings,
                        const std::atomic<bool>* interrupt, const ProgressCallback& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  const double t0 = settings.t0_s, t_end = t0 + settings.duration_s;
  // Boundaries closer than this are one boundary (an event on an output sample, say).
  const double eps = 1e-9 * std::max(1.0, std::abs(t_end));

  std::vector<double> events;
  for (double e : loop.control().eventTimes())
    if (e > t0 + eps && e < t_end - eps) events.push_back(e);
  std::sort(events.begin(), events.end());
  size_t next_event = 0;
  long k_out = 0, k_ctrl = 0;

  loop.setSampled(settings.sampled_control);
  VecX x = loop.initialState(t0, initial);
  double t = t0;
  auto finish = [&](RunStatus status, std::string message) {
    loop.setSegmentEnd(std::numeric_limits<double>::infinity());  // back to plain rhs calls
    result.status = status;
    result.message = std::move(message);
    result.end_time_s = t;
    result.samples = recorder.samples();
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  };

  try {
    if (settings.sampled_control) {
      loop.sampleControl(t, x);
      ++k_ctrl;
    }
    integrator.reset(t, x);
    recorder.record(t, loop.evaluateSignals(t, x));
    ++k_out;
    while (t < t_end - eps) {
      if (interrupt && interrupt->load())
        return finish(RunStatus::kInterrupted, "interrupted by signal");
      const double t_out = std::min(gridTime(t0, settings.output_rate_hz, k_out), t_end);
      const double t_ctrl = settings.sampled_control
                                ? gridTime(t0, settings.control_rate_hz, k_ctrl)
                                : std::numeric_limits<double>::infinity();
      const double t_evt =
          next_event < events.size() ? events[next_event] : std::numeric_limits<double>::infinity();
      const double t_next = std::min({t_out, t_ctrl, t_evt});
      loop.setSegmentEnd(t_next);
      integrator.advanceTo(t_next, x);
      t = t_next;

      bool reset = ClosedLoop::normaliseQuaternion(x, settings.quaternion_tolerance);
      if (t_evt <= t + eps) {
        while (next_event < events.size() && events[next_event] <= t + eps)
          ++next_event;
        reset = reset || settings.reset_at_events;
      }
      if (t_ctrl <= t + eps) {
        while (gridTime(t0, settings.control_rate_hz, k_ctrl) <= t + eps)
          ++k_ctrl;
        loop.sampleControl(t, x);
        reset = true;  // the held command jumps: a new smooth segment starts
      }
      if (reset) integrator.reset(t, x);
      if (t_out <= t + eps) {
        while (gridTime(t0, settings.output_rate_hz, k_out) <= t + eps)
          ++k_out;
        recorder.record(t, loop.evaluateSignals(t, x));
        if (progress) progress(t, t_end);
      }
    }
  } catch (const RecordSinkError&) {
    throw;  // an output problem, not a simulation failure (exit code 4)
  } catch (const IntegrationError& e) {
    t = e.time();
    return finish(RunStatus::kFailed, e.what());
  } catch (const std::exception& e) {
    return finish(RunStatus::kFailed, e.what());
  }
  return finish(RunStatus::kCompleted, "");
}

}  // namespace aiauv
