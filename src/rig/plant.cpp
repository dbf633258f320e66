#include "rig/plant.hpp"

#include <algorithm>
#include <cmath>

#include "rig/clock.hpp"
#include "sim/cvode.hpp"
#include "sim/integrators.hpp"

namespace tras::rig {
namespace {

/// The network in the controller's place inside sim::runClosedLoop: step() is one real-time
/// period (send the measurement, wait for the command). After a stop it returns zero at once.
class NetworkLink {
 public:
  NetworkLink(UdpSocket& sock, const sockaddr_in& rig, const PlantOptions& o, double Ts,
              std::uint32_t samples, const model::Limits& limits, std::int64_t t0,
              std::vector<results::TimingRow>& timing, PlantResult& res,
              const volatile std::sig_atomic_t* interrupted)
      : sock_(sock),
        rig_(rig),
        o_(o),
        limits_(limits),
        t0_(t0),
        samples_(samples),
        timing_(timing),
        res_(res),
        interrupted_(interrupted) {
    period_ = static_cast<std::int64_t>(std::llround(Ts * 1e9));
    const double guard = o.guard_s > 0 ? o.guard_s : Ts / 20;
    guard_ = static_cast<std::int64_t>(std::llround(guard * 1e9));
    timeout_samples_ =
        static_cast<std::uint32_t>(std::max(1.0, std::ceil(o.timeout_s / Ts - 1e-9)));
  }

  sim::Command step(const model::Output<double>& ym, double, double) {
    sim::Command c;
    c.u.setZero(), c.u_sat.setZero();
    if (stopped_) return c;
    // Since the previous step returned: the plant's integration of the previous sample.
    const std::int64_t integrated = last_return_ > 0 ? nowNs() - last_return_ : 0;
    const std::int64_t scheduled = t0_ + static_cast<std::int64_t>(k_) * period_;
    sleepUntil(scheduled);
    results::TimingRow row;
    row.k = k_, row.scheduled_ns = scheduled, row.wake_ns = nowNs();
    if (interrupted_ && *interrupted_) return stop(StopReason::Interrupted, "interrupted"), c;
    Measurement m;
    m.h.seq = k_;
    for (int i = 0; i < 4; ++i) m.y[static_cast<std::size_t>(i)] = ym[i];
    if (ym[0] <= limits_.alpha_h_min || ym[0] >= limits_.alpha_h_max) m.limits |= model::kStopH;
    if (ym[1] <= limits_.alpha_v_min || ym[1] >= limits_.alpha_v_max) m.limits |= model::kStopV;
    m.h.stamp_ns = nowNs();
    std::size_t n = encode(m, buf_);
    sock_.sendTo(buf_.data(), n, rig_);
    ++res_.samples_run;
    // Wait for the command answering sample k until just before the next period.
    const std::int64_t deadline = scheduled + period_ - guard_;
    bool got = false;
    while (!got && !stopped_) {
      sockaddr_in from{};
      n = sock_.recvUntil(buf_.data(), buf_.size(), deadline, from);
      if (n == 0) break;
      const Decoded d = decode(buf_.data(), n);
      if (d.error != DecodeError::None) {
        ++res_.bad;
        stop(d.error == DecodeError::NonFinite ? StopReason::NonFinite : StopReason::BadDatagram,
             std::string("bad datagram from the rig: ") + errorName(d.error));
        break;
      }
      if (d.type == Type::Stop) {
        const bool done = d.stop.reason == StopReason::Finished;
        stop(done ? StopReason::Finished : StopReason::PeerStopped,
             std::string("the rig stopped: ") + reasonName(d.stop.reason));
        break;
      }
      if (d.type != Type::Command) continue;  // a repeated Hello
      if (d.command.h.seq != k_) continue;    // a late answer to an earlier sample: discarded
      const std::int64_t arrived = nowNs();
      row.latency_ns = arrived - m.h.stamp_ns;
      hold_ = d.command.u;
      silent_ = 0;
      got = true;
    }
    row.compute_ns = integrated;
    if (!got && !stopped_) {
      row.miss = true;
      ++res_.late;
      // Timeout: this many own periods in a row without a command (a stall of the plant itself
      // costs one miss, not a timeout).
      if (++silent_ >= timeout_samples_)
        stop(StopReason::Timeout, "no command for " + std::to_string(o_.timeout_s) + " s");
      else if (res_.late > o_.max_late)
        stop(StopReason::Lost, std::to_string(res_.late) + " commands missed their period");
    }
    timing_.push_back(row);
    ++k_;
    if (stopped_) return c;
    c.u << hold_[0], hold_[1];
    c.u_sat = c.u;
    res_.final_command = hold_;
    if (k_ >= samples_) finished_ = true;
    last_return_ = nowNs();
    return c;
  }
  sim::Estimates estimates() const { return {}; }

  void stop(StopReason why, const std::string& detail) {
    if (stopped_) return;
    stopped_ = true;
    res_.reason = why;
    res_.detail = detail;
    res_.final_command = {0.0, 0.0};
    // Tell the rig (it may be gone: then nobody listens).
    StopMsg s;
    s.h.seq = k_;
    s.reason = why;
    for (int i = 0; i < 3; ++i) {
      s.h.stamp_ns = nowNs();
      const std::size_t n = encode(s, buf_);
      if (sock_.sendTo(buf_.data(), n, rig_)) ++res_.stop_datagrams;
    }
  }
  bool stopped() const { return stopped_; }
  bool finished() const { return finished_; }
  std::uint32_t samplesSent() const { return k_; }

 private:
  UdpSocket& sock_;
  sockaddr_in rig_;
  const PlantOptions& o_;
  model::Limits limits_;
  std::int64_t t0_, period_ = 0, guard_ = 0, last_return_ = 0;
  std::uint32_t timeout_samples_ = 1, silent_ = 0;
  std::uint32_t samples_, k_ = 0;
  std::vector<results::TimingRow>& timing_;
  PlantResult& res_;
  const volatile std::sig_atomic_t* interrupted_;
  std::array<double, 2> hold_{0, 0};
  Buffer buf_{};
  bool stopped_ = false, finished_ = false;
};

void truncate(sim::ClosedLoopTrace& tr, std::size_t n) {
  auto cut = [n](auto& v) {
    if (v.size() > n) v.resize(n);
  };
  cut(tr.t), cut(tr.r), cut(tr.y_seen), cut(tr.y_meas), cut(tr.x), cut(tr.u), cut(tr.u_sat);
  cut(tr.u_plant), cut(tr.est), cut(tr.flags);
}

}  // namespace

PlantResult servePlant(const config::Scenario& s, const sim::ClosedLoopInputs& in,
                       const sim::ClosedLoopOptions& run, UdpSocket& sock, const PlantOptions& o,
                       sim::ClosedLoopTrace& tr, std::vector<results::TimingRow>& timing,
                       const volatile std::sig_atomic_t* interrupted) {
  PlantResult res;
  const auto samples = static_cast<std::uint32_t>(in.r_h.size());
  timing.clear();
  timing.reserve(samples);
  // Wait for the rig's Hello; check that it runs the same sample time and sample count.
  Buffer buf{};
  sockaddr_in rig{};
  const std::int64_t give_up = nowNs() + static_cast<std::int64_t>(o.connect_timeout_s * 1e9);
  bool hello = false;
  while (!hello) {
    if (interrupted && *interrupted) {
      res.reason = StopReason::Interrupted;
      return res;
    }
    const std::int64_t until = std::min(give_up, nowNs() + 100'000'000);
    const std::size_t n = sock.recvUntil(buf.data(), buf.size(), until, rig);
    if (n == 0) {
      if (nowNs() >= give_up) {
        res.reason = StopReason::Timeout;
        res.detail = "no rig within " + std::to_string(o.connect_timeout_s) + " s";
        return res;
      }
      continue;
    }
    const Decoded d = decode(buf.data(), n);
    if (d.error != DecodeError::None || d.type != Type::Hello) continue;
    if (std::abs(d.hello.Ts - s.Ts) > 1e-12 * s.Ts || d.hello.samples != samples) {
      res.reason = StopReason::Mismatch;
      res.detail = "the rig runs Ts = " + std::to_string(d.hello.Ts) + " s, " +
                   std::to_string(d.hello.samples) + " samples; the scenario " +
                   std::to_string(s.Ts) + " s, " + std::to_string(samples) + " samples";
      StopMsg m;
      m.reason = StopReason::Mismatch;
      const std::size_t k = encode(m, buf);
      for (int i = 0; i < 3; ++i)
        if (sock.sendTo(buf.data(), k, rig)) ++res.stop_datagrams;
      return res;
    }
    hello = true;
  }
  const std::int64_t t0 = nowNs() + static_cast<std::int64_t>(o.start_delay_s * 1e9);
  std::visit(
      [&](const auto& m) {
        NetworkLink link(sock, rig, o, s.Ts, samples, m.params().limits, t0, timing, res,
                         interrupted);
        const auto& i = s.initial;
        const auto x0 = m.stateFrom(i.alpha_h, i.omega_h, i.w_h, i.alpha_v, i.omega_v, i.w_v);
        if (s.integrator.method == sim::Method::Cvode) {
          sim::CvodeStepper st(m, s.integrator.cvode);
          sim::runClosedLoop(m, st, link, in, run, x0, tr);
        } else {
          sim::FixedStepper<std::decay_t<decltype(m)>> st(m, s.integrator.method,
                                                          s.integrator.substeps);
          sim::runClosedLoop(m, st, link, in, run, x0, tr);
        }
        if (!link.stopped()) {
          if (tr.failed) {
            const bool stop = tr.failure.find("end stop") != std::string::npos;
            link.stop(stop ? StopReason::EndStop : StopReason::PlantFailed, tr.failure);
          } else {
            link.stop(StopReason::Finished, "every sample ran");
          }
        } else if (tr.failed && res.reason != StopReason::Finished) {
          tr.failed = false;  // after the stop the plant ran on with zero input: not this run
          tr.failure.clear();
        }
        truncate(tr, link.samplesSent());
      },
      s.model.model);
  return res;
}

}  // namespace tras::rig
