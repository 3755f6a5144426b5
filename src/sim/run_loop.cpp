#include "aiauv/sim/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <time.h>

#include "aiauv/dynamics/forward_dynamics.hpp"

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

/// The smallest k' >= k with gridTime(k') > t_limit. Jumps close to it first, so that no rate
/// makes this a long loop (gridTime is monotonic in k, so the answer is the same).
long firstIndexAfter(double t0, double rate_hz, long k, double t_limit) {
  const double estimate = std::floor((t_limit - t0) * rate_hz) - 1.0;
  if (estimate > static_cast<double>(k) && estimate < 9.0e18) {
    const long k_estimate = static_cast<long>(estimate);
    if (gridTime(t0, rate_hz, k_estimate) <= t_limit) k = k_estimate;
  }
  while (gridTime(t0, rate_hz, k) <= t_limit)
    ++k;
  return k;
}

std::string internalErrorMessage(const std::exception& e, const char* phase, double t) {
  char where[96];
  std::snprintf(where, sizeof where, " (in the run loop, %s at t = %.9g s)", phase, t);
  return std::string("internal error, please report: ") + e.what() + where;
}

/// CPU seconds the calling thread has used (POSIX CLOCK_THREAD_CPUTIME_ID; 0 if unavailable).
double threadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

RunResult runClosedLoop(ClosedLoop& loop, Integrator& integrator, Recorder& recorder,
                        const PlantState& initial, const RunSettings& settings,
                        const std::atomic<bool>* interrupt, const ProgressCallback& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start_s = threadCpuSeconds();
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
  DivergenceGuard guard(loop.plant(), settings.divergence);
  guard.start(x);
  integrator.setInterrupt(interrupt);
  const char* phase = "starting";  // for internal-error reports
  auto finish = [&](RunStatus status, std::string message) {
    loop.setSegmentEnd(std::numeric_limits<double>::infinity());  // back to plain rhs calls
    result.status = status;
    result.message = std::move(message);
    result.end_time_s = t;
    result.samples = recorder.samples();
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.cpu_time_s = threadCpuSeconds() - cpu_start_s;
    return result;
  };

  // Records the output sample at t and checks its signals; the message of a violation.
  auto recordSample = [&]() -> std::optional<std::string> {
    phase = "recording a sample";
    const ClosedLoop::Signals& signals = loop.evaluateSignals(t, x);
    recorder.record(t, signals);
    return guard.checkSignals(signals, loop.control().slidingVariable());
  };

  try {
    if (settings.sampled_control) {
      loop.sampleControl(t, x);
      ++k_ctrl;
    }
    integrator.reset(t, x);
    if (auto violation = recordSample()) return finish(RunStatus::kFailed, *violation);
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
      phase = "integrating";
      integrator.advanceTo(t_next, x);
      t = t_next;
      if (auto violation = guard.checkState(x)) return finish(RunStatus::kFailed, *violation);
      phase = "stepping the schedule";

      bool reset = ClosedLoop::normaliseQuaternion(x, settings.quaternion_tolerance);
      if (t_evt <= t + eps) {
        while (next_event < events.size() && events[next_event] <= t + eps)
          ++next_event;
        reset = reset || settings.reset_at_events;
      }
      if (t_ctrl <= t + eps) {
        k_ctrl = firstIndexAfter(t0, settings.control_rate_hz, k_ctrl, t + eps);
        phase = "sampling the control law";
        loop.sampleControl(t, x);
        reset = true;  // the held command jumps: a new smooth segment starts
      }
      if (reset) integrator.reset(t, x);
      if (t_out <= t + eps) {
        k_out = firstIndexAfter(t0, settings.output_rate_hz, k_out, t + eps);
        if (auto violation = recordSample()) return finish(RunStatus::kFailed, *violation);
        if (progress) progress(t, t_end);
      }
    }
  } catch (const RecordSinkError&) {
    throw;  // an output problem, not a simulation failure (exit code 4)
  } catch (const IntegrationInterrupted&) {
    return finish(RunStatus::kInterrupted, "interrupted by signal");
  } catch (const IntegrationError& e) {
    t = e.time();
    return finish(RunStatus::kFailed, e.what());
  } catch (const NumericalError& e) {
    return finish(RunStatus::kFailed, e.what());
  } catch (const std::exception& e) {
    // Anything else is a bug, not a property of the scenario: say so.
    result.internal_error = true;
    return finish(RunStatus::kFailed, internalErrorMessage(e, phase, t));
  }
  return finish(RunStatus::kCompleted, "");
}

}  // namespace aiauv
