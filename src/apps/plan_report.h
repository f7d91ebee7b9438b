// apps: CONTRACT.md's `plan` document.
#pragma once

#include "core/json_field.h"
#include "executive/executive.h"

namespace cogil {

Json attempt_json(const Attempt& attempt);
Json plan_json(const Plan& plan);

}  // namespace cogil
