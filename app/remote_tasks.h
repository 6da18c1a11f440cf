#pragma once
/// The tasks a worker rank of an MPI job can run (common/remote_work.h): every kind the
/// commands hand out, with its handler.
#include "common/remote_work.h"

namespace forkbench::app {

RemoteHandlers remoteTaskHandlers();

}  // namespace forkbench::app
