#include "cluster/session.hpp"

#ifdef TRAS_WITH_MPI

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "cluster/wire.hpp"
#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "util/error.hpp"

namespace tras::cluster {
namespace {

constexpr int kTagJob = 1, kTagResult = 2;
constexpr std::uint8_t kStop = 0, kJob = 1;
constexpr std::uint8_t kOk = 0, kInputError = 2, kInternalError = 1;

std::atomic<bool> g_terminated{false};
static_assert(std::atomic<bool>::is_always_lock_free);
/// Set when a worker sent no reply in time: MPI_Finalize would wait for it forever, so the
/// session aborts the job instead (after the resume command is printed).
std::atomic<bool> g_hung{false};

/// How long rank 0 waits for a worker's reply after its own slice: TRAS_MPI_REPLY_TIMEOUT
/// seconds when set (> 0), else max(600 s, 100 × rank 0's own slice time). The slices are equal
/// in size, so a live worker is late by a factor of its load, not by orders of magnitude.
std::chrono::duration<double> replyTimeout(std::chrono::duration<double> own) {
  if (const char* v = std::getenv("TRAS_MPI_REPLY_TIMEOUT")) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (end != v && s > 0) return std::chrono::duration<double>(s);
  }
  return std::max(std::chrono::duration<double>(600.0), 100.0 * own);
}

extern "C" void onSigterm(int) {
  g_terminated.store(true);
  std::signal(SIGTERM, SIG_DFL);  // a second one ends the process at once
}

/// Launched by mpirun/srun: the variables OpenMPI, PMIx and PMI set for every rank.
bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char msg[MPI_MAX_ERROR_STRING];
    int n = 0;
    MPI_Error_string(rc, msg, &n);
    throw RankLost(std::string("MPI ") + what + " failed: " + std::string(msg, n));
  }
}

using Clock = std::chrono::steady_clock;

/// Waits for a message: probes, yielding the core, for the first kSpin (a batch's reply or the
/// next batch usually comes within it: a sleep would add its own length to every batch), then
/// probes and sleeps 20 µs doubling to 1 ms (an idle rank leaves the core to the ranks that
/// compute). A SIGTERM (the launcher ending the job) is a RankLost, and so is `deadline` passing
/// (a hung worker).
MPI_Status waitFor(int source, int tag, bool watch_term,
                   Clock::time_point deadline = Clock::time_point::max(), double waited_for = 0) {
  constexpr auto kSpin = std::chrono::milliseconds(5);
  const Clock::time_point spin_until = Clock::now() + kSpin;
  auto pause = std::chrono::microseconds(20);
  for (;;) {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st), "probe");
    if (flag) return st;
    if (watch_term && g_terminated.load())
      throw RankLost(
          "the MPI job is ending (a rank stopped or the launcher was told to end it) "
          "while a batch was out on rank " +
          std::to_string(source));
    if (Clock::now() > deadline) {
      g_hung.store(true);
      char b[160];
      std::snprintf(b, sizeof b,
                    "rank %d sent no reply within %.0f s after rank 0 finished its own part of "
                    "the batch (hung?); the job is aborted",
                    source, waited_for);
      throw RankLost(b);
    }
    if (Clock::now() < spin_until) {
      std::this_thread::yield();
      continue;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(1000));
  }
}

std::vector<char> receive(int source, int tag, bool watch_term,
                          Clock::time_point deadline = Clock::time_point::max(),
                          double waited_for = 0) {
  const MPI_Status st = waitFor(source, tag, watch_term, deadline, waited_for);
  int n = 0;
  check(MPI_Get_count(&st, MPI_BYTE, &n), "get_count");
  std::vector<char> buf(static_cast<std::size_t>(n));
  check(MPI_Recv(buf.data(), n, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "recv");
  return buf;
}

/// Rank 0's side: the batch over all ranks.
class Dispatcher {
 public:
  explicit Dispatcher(int size) : size_(size), main_(std::this_thread::get_id()) {}

  std::vector<engine::CandidateScore> operator()(const std::vector<engine::ControllerSpec>& cands,
                                                 const engine::CampaignContext& ctx,
                                                 engine::Phase phase, int threads) {
    const std::size_t n = cands.size(), s = ctx.scenarios.size(), total = n * s;
    // MPI is called from the thread that initialised it only; elsewhere: the same result here.
    if (std::this_thread::get_id() != main_ || ctx.source.empty() || total == 0) {
      std::vector<engine::BatchSlice> one;
      one.push_back(engine::evaluateSlice(cands, ctx, phase, threads, 0, total));
      return engine::assembleBatch(std::move(one), n, ctx);
    }
    if (g_terminated.load()) throw RankLost("the MPI job is ending; no batch sent");
    const std::size_t R = static_cast<std::size_t>(size_);
    std::vector<std::vector<char>> out(R);
    std::vector<MPI_Request> sent;
    for (std::size_t r = 1; r < R; ++r) {
      const auto [b, e] = engine::slicePart(total, R, r);
      if (b == e) continue;
      const std::size_t first = b / s, last = (e - 1) / s + 1;
      Writer w;
      w.pod(kJob);
      w.str(ctx.source);
      w.pod<std::uint64_t>(ctx.models);
      w.pod<std::uint64_t>(s);
      w.pod(phase);
      w.pod<std::int32_t>(threads);
      w.pod<std::uint64_t>(b - first * s);
      w.pod<std::uint64_t>(e - first * s);
      w.pod<std::uint64_t>(last - first);
      for (std::size_t i = first; i < last; ++i) write(w, cands[i]);
      out[r] = w.bytes();
      MPI_Request req;
      check(MPI_Isend(out[r].data(), static_cast<int>(out[r].size()), MPI_BYTE, static_cast<int>(r),
                      kTagJob, MPI_COMM_WORLD, &req),
            "send");
      sent.push_back(req);
    }
    std::vector<engine::BatchSlice> slices(R);
    const auto [b0, e0] = engine::slicePart(total, R, 0);
    std::exception_ptr own_error;  // rethrown once the workers' replies are in
    const Clock::time_point t0 = Clock::now();
    try {
      slices[0] = engine::evaluateSlice(cands, ctx, phase, threads, b0, e0);
    } catch (...) {
      own_error = std::current_exception();
    }
    const Clock::time_point t1 = Clock::now();
    const auto wait = replyTimeout(t1 - t0);
    const auto deadline = t1 + std::chrono::duration_cast<Clock::duration>(wait);
    // Every reply first (a worker's error does not leave another's reply unread), then read.
    std::vector<std::vector<char>> in(R);
    for (std::size_t r = 1; r < R; ++r)
      if (!out[r].empty())
        in[r] = receive(static_cast<int>(r), kTagResult, true, deadline, wait.count());
    check(MPI_Waitall(static_cast<int>(sent.size()), sent.data(), MPI_STATUSES_IGNORE), "waitall");
    if (own_error) std::rethrow_exception(own_error);
    for (std::size_t r = 1; r < R; ++r) {
      const auto [b, e] = engine::slicePart(total, R, r);
      slices[r].begin = b, slices[r].end = e;
      if (b == e) continue;
      const std::vector<char>& buf = in[r];
      Reader rd(buf.data(), buf.size());
      const auto status = rd.pod<std::uint8_t>();
      if (status == kInputError) {
        std::string file = rd.str(), key = rd.str(), expected = rd.str();
        throw InputError(std::move(file), std::move(key), std::move(expected));
      }
      if (status != kOk) throw std::runtime_error("rank " + std::to_string(r) + ": " + rd.str());
      slices[r] = readBatchSlice(rd, b, e);
    }
    return engine::assembleBatch(std::move(slices), n, ctx);
  }

 private:
  int size_;
  std::thread::id main_;
};

/// A worker's campaign contexts, prepared from the same files as rank 0's.
class Contexts {
 public:
  const engine::CampaignContext& get(const std::string& source, std::size_t models) {
    Entry& slot = cache_[{source, models}];
    if (!slot.ctx) {
      // The file value stays alive: prepared scenarios point into it.
      slot.file = std::make_unique<config::CampaignFile>(engine::loadCampaign(source));
      slot.file->uncertainty.models = models;  // the nominal variant of a robust campaign: 0
      slot.ctx = std::make_unique<engine::CampaignContext>(engine::prepareContext(*slot.file));
    }
    return *slot.ctx;
  }

 private:
  struct Entry {
    std::unique_ptr<config::CampaignFile> file;
    std::unique_ptr<engine::CampaignContext> ctx;
  };
  std::map<std::pair<std::string, std::size_t>, Entry> cache_;
};

Writer serveJob(Reader& rd, Contexts& contexts) {
  const std::string source = rd.str();
  const auto models = rd.pod<std::uint64_t>(), s = rd.pod<std::uint64_t>();
  const auto phase = rd.pod<engine::Phase>();
  const auto threads = rd.pod<std::int32_t>();
  const auto b = rd.pod<std::uint64_t>(), e = rd.pod<std::uint64_t>();
  const auto n = rd.pod<std::uint64_t>();
  if (n > (e - b) + 1 || n == 0) throw std::runtime_error("cluster message: bad candidate count");
  std::vector<engine::ControllerSpec> cands;
  cands.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) cands.push_back(readControllerSpec(rd));
  const engine::CampaignContext& ctx = contexts.get(source, models);
  if (ctx.scenarios.size() != s)
    throw std::runtime_error("campaign " + source + " prepares " +
                             std::to_string(ctx.scenarios.size()) + " runs per candidate here, " +
                             std::to_string(s) + " on rank 0 (files differ between the ranks?)");
  const engine::BatchSlice slice = engine::evaluateSlice(cands, ctx, phase, threads, b, e);
  Writer w;
  w.pod(kOk);
  write(w, slice);
  return w;
}

}  // namespace

bool built() {
  return true;
}

Session::Session(int& argc, char**& argv) {
  if (!launched()) return;
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return;
  initialised_ = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ > 1 && rank_ == 0) {
    std::signal(SIGTERM, onSigterm);
    auto d = std::make_shared<Dispatcher>(size_);
    engine::setBatchDispatch([d](const auto& c, const auto& ctx, auto phase, int threads) {
      return (*d)(c, ctx, phase, threads);
    });
  }
}

Session::~Session() {
  if (!initialised_) return;
  if (g_hung.load()) {
    // A worker that never answers would hold MPI_Finalize (and the job) forever.
    std::fflush(stdout), std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 130);
  }
  if (rank_ == 0 && size_ > 1) {
    engine::setBatchDispatch({});
    if (!g_terminated.load()) {
      const std::uint8_t stop = kStop;
      for (int r = 1; r < size_; ++r) MPI_Send(&stop, 1, MPI_BYTE, r, kTagJob, MPI_COMM_WORLD);
    }
  }
  if (g_terminated.load()) return;  // the launcher is ending the job: no collective finalise
  MPI_Finalize();
}

int Session::serve() {
  Contexts contexts;
  // Test hook (tests/cluster): the last rank kills itself (SIGKILL, as `kill -9`) when the
  // batch after the first N arrives.
  const char* hook = std::getenv("TRAS_MPI_TEST_KILL_AFTER");
  const long kill_after = hook && rank_ == size_ - 1 ? std::atol(hook) : -1;
  // Test hook: the last rank hangs (sleeps forever, alive) when the batch after the first N
  // arrives: rank 0's reply timeout must end the job.
  const char* hang = std::getenv("TRAS_MPI_TEST_HANG_AFTER");
  const long hang_after = hang && rank_ == size_ - 1 ? std::atol(hang) : -1;
  for (long served = 0;; ++served) {
    const std::vector<char> buf = receive(0, kTagJob, false);
    Reader rd(buf.data(), buf.size());
    if (rd.pod<std::uint8_t>() == kStop) return 0;
    if (served == kill_after) std::raise(SIGKILL);
    if (served == hang_after)
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    Writer reply;
    try {
      reply = serveJob(rd, contexts);
    } catch (const InputError& e) {
      reply = Writer();
      reply.pod(kInputError);
      reply.str(e.file()), reply.str(e.key()), reply.str(e.expected());
    } catch (const std::exception& e) {
      reply = Writer();
      reply.pod(kInternalError);
      reply.str(e.what());
    }
    const std::vector<char>& bytes = reply.bytes();
    if (MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kTagResult,
                 MPI_COMM_WORLD) != MPI_SUCCESS)
      return 1;
  }
}

}  // namespace tras::cluster

#else  // a build without MPI: one process

namespace tras::cluster {

bool built() {
  return false;
}
Session::Session(int&, char**&) {}
Session::~Session() = default;
int Session::serve() {
  return 0;
}

}  // namespace tras::cluster

#endif
