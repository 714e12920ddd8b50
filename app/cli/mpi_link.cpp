// MPI for sweeps (mpi_link.h).
#include "app/cli/mpi_link.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "engine/core/error.h"

#ifdef SAR_HAVE_MPI
#include <mpi.h>
#endif

namespace sar::cli::mpi {

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

namespace {
bool skipped = false;
}  // namespace

void skip_finalize() { skipped = true; }
bool finalize_skipped() { return skipped; }

#ifdef SAR_HAVE_MPI

bool built() { return true; }

Session::Session() {
  if (!launched()) return;
  MPI_Init(nullptr, nullptr);
  // A failed peer is the sweep's to handle (it reschedules a silent rank's run), not an abort.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (launched() && !skipped) MPI_Finalize();
}

void send(int dest, int tag, const std::string& data) {
  if (MPI_Send(data.data(), static_cast<int>(data.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD) !=
      MPI_SUCCESS)
    throw RuntimeFailure("MPI: cannot send to rank " + std::to_string(dest));
}

bool send_until(int dest, int tag, const std::string& data, const std::function<bool()>& give_up) {
  // The buffer must outlive a send nobody waits for any more: such a copy is left behind.
  auto* buffer = new std::string(data);
  MPI_Request request;
  if (MPI_Isend(buffer->data(), static_cast<int>(buffer->size()), MPI_CHAR, dest, tag,
                MPI_COMM_WORLD, &request) != MPI_SUCCESS) {
    delete buffer;
    throw RuntimeFailure("MPI: cannot send to rank " + std::to_string(dest));
  }
  for (;;) {
    int done = 0;
    if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) {
      delete buffer;
      throw RuntimeFailure("MPI: cannot send to rank " + std::to_string(dest));
    }
    if (done) {
      delete buffer;
      return true;
    }
    if (give_up()) {
      MPI_Request_free(&request);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool try_receive(int from, int& source, int& tag, std::string& data, int want) {
  int flag = 0;
  MPI_Status status;
  if (MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, want < 0 ? MPI_ANY_TAG : want, MPI_COMM_WORLD,
                 &flag, &status) != MPI_SUCCESS)
    throw RuntimeFailure("MPI: probe failed");
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::vector<char> buf(static_cast<std::size_t>(count));
  if (MPI_Recv(buf.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE) != MPI_SUCCESS)
    throw RuntimeFailure("MPI: cannot receive from rank " + std::to_string(status.MPI_SOURCE));
  source = status.MPI_SOURCE;
  tag = status.MPI_TAG;
  data.assign(buf.begin(), buf.end());
  return true;
}

#else

bool built() { return false; }

Session::Session() {
  if (launched())
    throw InputError(
        "started by an MPI launcher, but this sar was built without MPI (install libopenmpi-dev "
        "and rebuild; scripts/setup.sh does)");
}

Session::~Session() = default;

void send(int, int, const std::string&) { throw LogicError("mpi::send: built without MPI"); }

bool send_until(int, int, const std::string&, const std::function<bool()>&) {
  throw LogicError("mpi::send_until: built without MPI");
}

bool try_receive(int, int&, int&, std::string&, int) {
  throw LogicError("mpi::try_receive: built without MPI");
}

#endif

}  // namespace sar::cli::mpi
