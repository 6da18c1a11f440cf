#include "common/remote_work.h"

#include "common/byte_message.h"
#include "common/errors.h"
#include "common/mpi_api.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <thread>
#include <vector>

namespace forkbench {

namespace {

constexpr int kHelloTag = 11, kTaskTag = 12, kResultTag = 13, kStopTag = 14;
constexpr auto kPollPause = std::chrono::milliseconds(1);

std::atomic<RemoteWork*> activeWork{nullptr};

struct Reply {
    bool ok = false;
    std::string bytes;
};

}  // namespace

RemoteWork* RemoteWork::active() { return activeWork.load(); }

std::string remoteContext(nlohmann::json fields) {
    fields["working_directory"] = std::filesystem::current_path().string();
    return fields.dump();
}

nlohmann::json readRemoteContext(const std::string& context) {
    nlohmann::json fields = nlohmann::json::parse(context);
    const std::string there = fields.at("working_directory").get<std::string>();
    const std::string here = std::filesystem::current_path().string();
    if (there != here)
        throw InputError("MPI: this rank runs in " + here + ", rank 0 in " + there +
                         " (start every rank in the same directory of a shared file system)");
    return fields;
}

int simulationThreads(int jobs) {
    const RemoteWork* work = RemoteWork::active();
    return work ? std::max(1, work->slots()) : jobs;
}

#ifdef FORKBENCH_WITH_MPI

namespace {

void sendBytes(const std::string& bytes, int rank, int tag) {
    PMPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, rank, tag, MPI_COMM_WORLD);
}

std::string receiveBytes(const MPI_Status& status) {
    int count = 0;
    PMPI_Get_count(&status, MPI_CHAR, &count);
    std::string bytes(static_cast<std::size_t>(count), '\0');
    PMPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return bytes;
}

/// A message waiting for this rank from `source` (any tag), if there is one now.
bool probe(int source, MPI_Status& status) {
    int flag = 0;
    PMPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    return flag != 0;
}

}  // namespace

struct RemoteWork::Dispatcher {
    explicit Dispatcher(int ranks) : credits(static_cast<std::size_t>(ranks), 0), said(static_cast<std::size_t>(ranks), false) {}

    struct Task {
        std::uint64_t id;
        std::string message;
    };

    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    std::deque<Task> queue;
    std::map<std::uint64_t, std::promise<Reply>> waiting;  ///< queued or out
    std::vector<int> credits;  ///< free threads per rank (index 0 unused)
    std::vector<bool> said;    ///< hello received, per rank
    int hellos = 0, slots = 0;
    std::uint64_t nextId = 0;
    bool stopping = false;
    bool submitted = false;  ///< a task queued since the dispatcher last looked
    std::thread thread;

    int workers() const { return static_cast<int>(credits.size()) - 1; }

    void handle(const MPI_Status& status) {
        const std::string bytes = receiveBytes(status);
        const int rank = status.MPI_SOURCE;
        std::lock_guard<std::mutex> lock(mutex);
        if (status.MPI_TAG == kHelloTag) {
            ByteReader in(bytes, "MPI hello of rank " + std::to_string(rank));
            const int threads = std::max(1, in.get<int>());
            if (!said[static_cast<std::size_t>(rank)]) {
                said[static_cast<std::size_t>(rank)] = true;
                credits[static_cast<std::size_t>(rank)] = threads;
                slots += threads;
                ++hellos;
            }
        } else if (status.MPI_TAG == kResultTag) {
            ByteReader in(bytes, "MPI result from rank " + std::to_string(rank));
            const auto id = in.get<std::uint64_t>();
            Reply reply;
            reply.ok = in.get<std::uint8_t>() != 0;
            reply.bytes = in.getString();
            if (!reply.ok) reply.bytes = "MPI rank " + std::to_string(rank) + ": " + reply.bytes;
            ++credits[static_cast<std::size_t>(rank)];
            auto found = waiting.find(id);
            if (found != waiting.end()) {
                found->second.set_value(std::move(reply));
                waiting.erase(found);
            }
        }
        changed.notify_all();
    }

    /// Hands queued tasks to free threads, the rank with the most free threads first.
    void sendQueued() {
        std::lock_guard<std::mutex> lock(mutex);
        while (!queue.empty()) {
            const auto most = std::max_element(credits.begin() + 1, credits.end());
            if (*most <= 0) return;
            sendBytes(queue.front().message, static_cast<int>(most - credits.begin()), kTaskTag);
            --*most;
            queue.pop_front();
        }
    }

    void run() {
        for (;;) {
            bool received = false;
            for (MPI_Status status; probe(MPI_ANY_SOURCE, status);) {
                handle(status);
                received = true;
            }
            sendQueued();
            std::unique_lock<std::mutex> lock(mutex);
            if (stopping && waiting.empty() && hellos == workers()) break;
            if (!received) changed.wait_for(lock, kPollPause, [&] { return submitted; });
            submitted = false;
        }
        for (int rank = 1; rank <= workers(); ++rank) sendBytes("", rank, kStopTag);
    }
};

RemoteWork::RemoteWork(const MpiSession& session) {
    if (session.size() < 2) throw ComputationError("MPI: no worker rank to hand work to");
    dispatcher_ = std::make_unique<Dispatcher>(session.size());
    dispatcher_->thread = std::thread([d = dispatcher_.get()] { d->run(); });
    activeWork = this;
}

RemoteWork::~RemoteWork() {
    activeWork = nullptr;
    {
        std::lock_guard<std::mutex> lock(dispatcher_->mutex);
        dispatcher_->stopping = true;
    }
    dispatcher_->changed.notify_all();
    dispatcher_->thread.join();
}

int RemoteWork::workerRanks() const { return dispatcher_->workers(); }

int RemoteWork::slots() const {
    std::unique_lock<std::mutex> lock(dispatcher_->mutex);
    dispatcher_->changed.wait(lock, [&] { return dispatcher_->hellos == dispatcher_->workers(); });
    return dispatcher_->slots;
}

std::string RemoteWork::call(const std::string& kind, const std::string& context, const std::string& payload) {
    std::future<Reply> result;
    {
        std::lock_guard<std::mutex> lock(dispatcher_->mutex);
        const std::uint64_t id = dispatcher_->nextId++;
        ByteWriter message;
        message.put(id).put(kind).put(context).put(payload);
        dispatcher_->queue.push_back({id, message.release()});
        result = dispatcher_->waiting[id].get_future();
        dispatcher_->submitted = true;
    }
    dispatcher_->changed.notify_all();
    Reply reply = result.get();
    if (!reply.ok) throw ComputationError(reply.bytes);
    return std::move(reply.bytes);
}

void serveRemoteWork(const MpiSession&, int threads, const RemoteHandlers& handlers) {
    struct Task {
        std::uint64_t id;
        std::string kind, context, payload;
    };
    std::mutex mutex;
    std::condition_variable taskArrived, resultReady;
    std::deque<Task> tasks;
    std::deque<std::string> results;
    bool stop = false;

    auto work = [&] {
        for (;;) {
            Task task;
            {
                std::unique_lock<std::mutex> lock(mutex);
                taskArrived.wait(lock, [&] { return stop || !tasks.empty(); });
                if (tasks.empty()) return;
                task = std::move(tasks.front());
                tasks.pop_front();
            }
            ByteWriter reply;
            reply.put(task.id);
            try {
                const auto handler = handlers.find(task.kind);
                if (handler == handlers.end()) throw ComputationError("no handler for the task kind \"" + task.kind + "\"");
                reply.put(std::uint8_t{1}).put(handler->second(task.context, task.payload));
            } catch (const std::exception& e) {
                reply.put(std::uint8_t{0}).put(std::string(e.what()));
            }
            std::lock_guard<std::mutex> lock(mutex);
            results.push_back(reply.release());
            resultReady.notify_one();
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(work);

    ByteWriter hello;
    sendBytes(hello.put(std::max(1, threads)).bytes(), 0, kHelloTag);
    for (bool stopped = false; !stopped;) {
        std::deque<std::string> ready;
        {
            std::unique_lock<std::mutex> lock(mutex);
            resultReady.wait_for(lock, kPollPause, [&] { return !results.empty(); });
            ready.swap(results);
        }
        for (const std::string& r : ready) sendBytes(r, 0, kResultTag);
        for (MPI_Status status; !stopped && probe(0, status);) {
            const std::string bytes = receiveBytes(status);
            if (status.MPI_TAG == kStopTag) {
                stopped = true;
                break;
            }
            ByteReader in(bytes, "MPI task");
            Task task;
            task.id = in.get<std::uint64_t>();
            task.kind = in.getString();
            task.context = in.getString();
            task.payload = in.getString();
            std::lock_guard<std::mutex> lock(mutex);
            tasks.push_back(std::move(task));
            taskArrived.notify_one();
        }
    }
    {
        std::lock_guard<std::mutex> lock(mutex);
        stop = true;
    }
    taskArrived.notify_all();
    for (std::thread& t : pool) t.join();
}

#else

struct RemoteWork::Dispatcher {};
RemoteWork::RemoteWork(const MpiSession&) { throw ComputationError("MPI: this forkbench was built without MPI"); }
RemoteWork::~RemoteWork() = default;
int RemoteWork::workerRanks() const { return 0; }
int RemoteWork::slots() const { return 0; }
std::string RemoteWork::call(const std::string&, const std::string&, const std::string&) {
    throw ComputationError("MPI: this forkbench was built without MPI");
}
void serveRemoteWork(const MpiSession&, int, const RemoteHandlers&) {}

#endif

}  // namespace forkbench
