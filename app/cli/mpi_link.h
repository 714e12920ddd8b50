#pragma once
/// MPI for sweeps (`mpirun -n N sar experiment run SPEC`, docs/architecture.md §10): a thin
/// layer over Open MPI that the rest of sar sees as strings sent between ranks. `sar` builds
/// without MPI too (CMake option SAR_WITH_MPI); then launched() still tells that it was started
/// by mpirun, so that N copies do not each run the whole sweep.

#include <functional>
#include <string>

namespace sar::cli::mpi {

/// This sar was built with MPI.
bool built();
/// The process was started by an MPI launcher (mpirun, srun) as one of several ranks or one:
/// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE is set.
bool launched();

/// MPI_Init on construction, MPI_Finalize on destruction (one per process, only when launched()).
/// Throws sar::InputError when launched() but built() is false.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// After a rank died: MPI_Finalize waits for every rank, the dead one too (Open MPI 4.1 under
/// `mpirun --enable-recovery`), so this process ends without it.
void skip_finalize();
/// skip_finalize() was called.
bool finalize_skipped();

/// Sends `data` to rank `dest` with `tag` (blocking until it can be reused).
void send(int dest, int tag, const std::string& data);
/// Sends `data` to rank `dest`, waiting until it is taken or `give_up()` (asked every
/// millisecond) says to stop waiting: for a peer that may be dead, or gone, which a blocking send
/// would wait for forever. False when it gave up (the message may still arrive, or never).
bool send_until(int dest, int tag, const std::string& data, const std::function<bool()>& give_up);
/// A message waiting from `from` (-1: any rank) with `want` tag (-1: any), received into
/// source, tag and data; false when none is waiting. Never blocks.
bool try_receive(int from, int& source, int& tag, std::string& data, int want = -1);

}  // namespace sar::cli::mpi
