#pragma once
// MPI campaigns. Under a launcher (mpirun, or srun with PMIx) rank 0 runs the command and
// spreads every batch of the engine over the ranks (engine::setBatchDispatch): a static
// partition of the flat run index, each rank on its TBB threads, results assembled in index
// order, so the scores are bit-identical to one process for any rank and thread count. The
// other ranks serve batches (they load the campaign files themselves; only controller specs
// and scores travel: cluster/wire.hpp) until rank 0 ends. Without a launcher, or in a build
// without MPI (TRAS_WITH_MPI off), a Session does nothing.
#include <stdexcept>
#include <string>

namespace tras::cluster {

/// The job ended under a batch (a rank was killed or failed and the launcher stopped the
/// job, or rank 0 was told to terminate): the batch is lost, the journal holds every complete
/// batch before it.
class RankLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True when this build has MPI.
bool built();

class Session {
 public:
  /// Initialises MPI when a launcher started this process; rank 0 of several installs the
  /// batch dispatcher.
  Session(int& argc, char**& argv);
  /// Rank 0 tells the workers to stop; MPI is finalised.
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool worker() const { return rank_ > 0; }
  /// A worker's loop: serves batches until rank 0 says stop; returns the exit code.
  int serve();

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace tras::cluster
