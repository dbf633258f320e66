#include "rig/loop.hpp"

#include <algorithm>
#include <cmath>

#include "rig/clock.hpp"

namespace tras::rig {
namespace {
constexpr double kLimitSlack = 1e-12;  // the runtime saturates exactly; this only absorbs rounding

bool finite(const std::array<double, 4>& y) {
  for (double v : y)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

LoopResult runRigLoop(RigIo& io, GainController& ctrl, const std::vector<double>& r_h,
                      const std::vector<double>& r_v, const LoopOptions& o,
                      std::vector<RigRow>& rows, std::vector<results::TimingRow>& timing,
                      const volatile std::sig_atomic_t* interrupted) {
  LoopResult res;
  rows.clear(), timing.clear();
  rows.reserve(o.samples), timing.reserve(o.samples);
  const auto period = static_cast<std::int64_t>(std::llround(o.Ts * 1e9));
  const auto timeout_samples =
      static_cast<std::uint32_t>(std::max(1.0, std::ceil(o.timeout_s / o.Ts - 1e-9)));
  const auto lead = static_cast<std::int64_t>(std::llround(o.lead_s * 1e9));
  auto stopped = [&](StopReason why, std::uint32_t next) {
    res.reason = why;
    res.stop_datagrams = io.stop(next, why);
    res.final_command = {0.0, 0.0};
    return res;
  };
  auto isInterrupted = [&] { return interrupted && *interrupted; };

  Sample s;
  const std::int64_t t_start = nowNs();
  if (!io.start(o.Ts, o.samples, t_start + static_cast<std::int64_t>(o.connect_timeout_s * 1e9),
                s)) {
    if (isInterrupted()) return stopped(StopReason::Interrupted, 0);
    res.detail = "no first measurement within " + std::to_string(o.connect_timeout_s) + " s";
    return stopped(StopReason::Timeout, 0);
  }
  const std::int64_t first_arrival = nowNs();
  // The schedule t0 + k Ts, anchored on the plant's stamp of sample 0 when it is on this host's
  // clock (0 <= arrival - stamp < Ts): a late first wake-up then does not shift every period.
  // Else (another clock) on the arrival.
  const std::int64_t age = first_arrival - s.stamp_ns;
  const std::int64_t anchor = age >= 0 && age < period ? s.stamp_ns : first_arrival;
  const std::int64_t t0 = anchor - lead;
  // Sample 0 counts as on time: its "wake-up" is the schedule's origin.
  std::int64_t wake = t0;
  std::uint32_t silent = 0;  // consecutive periods without a measurement
  std::uint32_t k = 0;
  bool have = true;
  for (;;) {
    if (have) {
      // A measurement of sample k = s.seq: check, step, check, send.
      results::TimingRow tr;
      tr.k = s.seq;
      tr.scheduled_ns = t0 + static_cast<std::int64_t>(s.seq) * period;
      tr.wake_ns = wake;
      if (!finite(s.y)) {
        res.detail = "measurement " + std::to_string(s.seq) + " is not finite";
        return stopped(StopReason::NonFinite, s.seq);
      }
      const model::Limits& L = o.angle_limits;
      if ((s.limits & (model::kStopH | model::kStopV)) || s.y[0] <= L.alpha_h_min ||
          s.y[0] >= L.alpha_h_max || s.y[1] <= L.alpha_v_min || s.y[1] >= L.alpha_v_max) {
        res.detail = "an angle reached its end stop at sample " + std::to_string(s.seq);
        return stopped(StopReason::EndStop, s.seq);
      }
      const std::size_t i = s.seq < r_h.size() ? s.seq : r_h.size() - 1;
      const std::int64_t c0 = nowNs();
      const model::Output<double> y(s.y[0], s.y[1], s.y[2], s.y[3]);
      const sim::Command c = ctrl.step(y, r_h[i], r_v[i]);
      const std::array<double, 2> u{c.u_sat[0], c.u_sat[1]};
      for (int j = 0; j < 2; ++j) {
        if (!std::isfinite(u[j])) {
          res.detail = "command " + std::to_string(j) + " is not finite";
          return stopped(StopReason::NonFinite, s.seq);
        }
        if (u[j] < ctrl.uMin()[j] - kLimitSlack || u[j] > ctrl.uMax()[j] + kLimitSlack) {
          res.detail = "command " + std::to_string(j) + " outside the gain file's limits";
          return stopped(StopReason::CommandLimit, s.seq);
        }
      }
      io.write(s, u);
      const std::int64_t sent = nowNs();
      tr.compute_ns = sent - c0;
      tr.latency_ns = sent - s.stamp_ns;
      timing.push_back(tr);
      RigRow row;
      row.seq = s.seq, row.r_h = r_h[i], row.r_v = r_v[i], row.y = s.y;
      row.u = {c.u[0], c.u[1]}, row.u_sat = u;
      row.est = ctrl.estimates();
      row.limits = s.limits;
      rows.push_back(row);
      res.final_command = u;
      ++res.samples_run;
      silent = 0;
      k = s.seq + 1;
      if (k >= o.samples) return stopped(StopReason::Finished, k);
    }
    // Sleep to the period of sample k, then wait for its measurement until the next period.
    const std::int64_t scheduled = t0 + static_cast<std::int64_t>(k) * period;
    sleepUntil(scheduled);
    wake = nowNs();
    if (isInterrupted()) return stopped(StopReason::Interrupted, k);
    const ReadResult rr = io.read(k, scheduled + period, s);
    res.late += rr.late;
    if (isInterrupted()) return stopped(StopReason::Interrupted, k);
    if (res.late > o.max_late) {
      res.detail = std::to_string(res.late) + " late or out-of-order measurements";
      return stopped(StopReason::OutOfOrder, k);
    }
    have = false;
    switch (rr.status) {
      case ReadStatus::Bad:
        ++res.bad;
        res.detail = std::string("bad datagram: ") + errorName(rr.error);
        return stopped(
            rr.error == DecodeError::NonFinite ? StopReason::NonFinite : StopReason::BadDatagram,
            k);
      case ReadStatus::Stopped:
        res.detail = std::string("the plant stopped: ") + reasonName(rr.peer_reason);
        return stopped(StopReason::PeerStopped, k);
      case ReadStatus::Timeout: {
        results::TimingRow tr;
        tr.k = k, tr.scheduled_ns = scheduled, tr.wake_ns = wake, tr.miss = true;
        timing.push_back(tr);
        ++res.lost;
        // Timeout: this many of the loop's own periods in a row without a measurement (a stall
        // of this process is not the plant's silence: it costs one miss, then it catches up).
        if (++silent >= timeout_samples) {
          res.detail = "no measurement for " + std::to_string(o.timeout_s) + " s (sample " +
                       std::to_string(k) + ")";
          return stopped(StopReason::Timeout, k);
        }
        if (res.lost > o.max_lost) {
          res.detail = std::to_string(res.lost) + " samples without a measurement";
          return stopped(StopReason::Lost, k);
        }
        if (++k >= o.samples) return stopped(StopReason::Finished, k);
        break;
      }
      case ReadStatus::Ok:
        if (s.seq > k) {
          // Samples k .. seq-1 never came: lost.
          res.lost += s.seq - k;
          if (res.lost > o.max_lost) {
            res.detail = std::to_string(res.lost) + " samples without a measurement";
            return stopped(StopReason::Lost, s.seq);
          }
        }
        if (s.seq >= o.samples) {
          res.detail = "measurement " + std::to_string(s.seq) + " is beyond the run's samples";
          return stopped(StopReason::OutOfOrder, k);
        }
        have = true;
        break;
    }
  }
}

}  // namespace tras::rig
