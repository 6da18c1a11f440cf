#pragma once
/// The readers of test.json's sections (common/test_definition.cpp reads the rest): the
/// obstacle (`obstacle`), the braking manoeuvre (`braking`) and the payload (`payload`).
/// Each quotes the file and the field in its InputError.
#include "common/json_input.h"
#include "common/test_definition.h"

#include <string>

namespace forkbench {

/// `key` holds a record time in [0, record length). @throws InputError quoting the value.
void checkWithinRecord(const JsonObject& o, const std::string& key, double value_s, double recordLength_s);

/// `root`'s "obstacle": trapezoid, profile or mesh, with x_position_m.
ObstacleDefinition readObstacle(const JsonObject& root);

/// `root`'s "braking": when the brakes come on, how far and how fast; start_s inside a
/// record of `recordLength_s`.
BrakingDefinition readBraking(const JsonObject& root, double recordLength_s);
/// The "lift" block; `withValve`: a lift cycle, whose valve command is required.
LiftDefinition readLift(const JsonObject& root, double recordLength_s, bool withValve);

/// `root`'s "payload": a rigid load on a body (the forks by default).
PayloadDefinition readPayload(const JsonObject& root);

}  // namespace forkbench
