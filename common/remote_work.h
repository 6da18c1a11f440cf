#pragma once
/// The commands' independent simulations spread over the ranks of an MPI job: campaign
/// cases, the calibration's evaluations (a Jacobian's finite-difference columns are one
/// batch) and the diagnosis's candidate evaluations. Under `mpirun -np N forkbench CMD ...`
/// rank 0 runs the command as without MPI; where the command would run a simulation on one
/// of its --jobs threads, it hands the task to a worker thread of the ranks 1..N-1 instead,
/// and runs as many threads as the workers have, each waiting for its task's result. The
/// command line is the same; every rank parses it.
///
/// A task is (kind, context, payload). The kind names the handler; the context says what to
/// build before the task can run (the command's input files and settings, as JSON), so a
/// worker needs no state from rank 0 but the task: it builds each context once, keeps it
/// (ContextCache) and runs the payload's work on it. A result is the same bytes a local run
/// would give (byte_message.h), so the command's output does not depend on the ranks.
/// Workers read the inputs themselves: the input and output folders must be on a file
/// system every rank sees, as a cluster's home or project space is.
///
/// The protocol (one thread per rank talks to MPI, so MPI_THREAD_SERIALIZED suffices):
///   worker -> 0  hello   its thread count: rank 0 sends it at most that many tasks at once
///   0 -> worker  task    id, kind, context, payload
///   worker -> 0  result  id, ok, bytes (the result, or the handler's error message)
///   0 -> worker  stop    when rank 0's command has ended and no task is out
/// Rank 0 polls with a 1 ms pause instead of blocking in MPI (OpenMPI's blocking calls
/// spin, and rank 0 would take a core from a worker on the same node).
#include "common/mpi_session.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace forkbench {

/// A task a worker knows: builds (or finds in its cache) what `context` describes and
/// returns the payload's result as bytes. What it throws is sent back as the task's error.
using RemoteHandler = std::function<std::string(const std::string& context, const std::string& payload)>;
using RemoteHandlers = std::map<std::string, RemoteHandler>;

/// Rank 0's side: one dispatcher thread owns the rank's MPI calls; any thread may call().
class RemoteWork {
public:
    /// Starts the dispatcher and makes this the process's active() one.
    /// @throws ComputationError if the session has no worker rank.
    explicit RemoteWork(const MpiSession& session);
    /// Waits for the tasks still out, tells every worker to stop.
    ~RemoteWork();
    RemoteWork(const RemoteWork&) = delete;
    RemoteWork& operator=(const RemoteWork&) = delete;

    /// The RemoteWork of this process: null unless it is rank 0 of an MPI job with workers.
    static RemoteWork* active();

    int workerRanks() const;
    /// The worker threads of every rank together (waits until each rank has said hello).
    int slots() const;
    /// Runs the task on a free worker thread and returns its result. Thread-safe; blocks.
    /// @throws ComputationError naming the rank, with the handler's message, if it failed.
    std::string call(const std::string& kind, const std::string& context, const std::string& payload);

private:
    struct Dispatcher;
    std::unique_ptr<Dispatcher> dispatcher_;
};

/// The threads a loop of simulations should run on: every worker thread when there are
/// worker ranks (rank 0's threads only wait for them), else `jobs`.
int simulationThreads(int jobs);

/// A worker rank's whole life: `threads` threads run the tasks rank 0 sends with the
/// handler of their kind, until rank 0 says stop.
void serveRemoteWork(const MpiSession& session, int threads, const RemoteHandlers& handlers);

/// A task's context as text: `fields` and rank 0's working directory (the workers resolve
/// the command's relative paths as rank 0 does, and say so when they cannot).
std::string remoteContext(nlohmann::json fields);
/// The fields back. @throws InputError when this rank runs in another directory.
nlohmann::json readRemoteContext(const std::string& context);

/// What a handler builds once per context and keeps for the rest of the job. Thread-safe;
/// a context is built by the first task that needs it, the others wait for it.
template <class T>
class ContextCache {
public:
    template <class Build>
    std::shared_ptr<const T> get(const std::string& context, Build build) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto found = built_.find(context);
        if (found != built_.end()) return found->second;
        std::shared_ptr<const T> made = build(context);
        built_.emplace(context, made);
        return made;
    }

private:
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const T>> built_;
};

}  // namespace forkbench
