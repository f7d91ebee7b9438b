// executive: CONTRACT.md's `sequence` and `plan` documents.
#pragma once

#include "core/json_field.h"
#include "executive/executive.h"

namespace cogil {

Json sequence_json(const Command& command, const SequenceResult& result);
Json attempt_json(const Attempt& attempt);
Json plan_json(const Plan& plan);

}  // namespace cogil
