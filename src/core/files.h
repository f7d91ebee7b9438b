// core: reading and writing the scene and demonstration files of CONTRACT.md, fully validated.
#pragma once

#include <string>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

// Throws InputError naming the file, the field and the value at fault.
Scene read_scene(const std::string& path);
Scene parse_scene(const Json& json, const std::string& where);
Json to_json(const Scene& scene);

Demonstration read_demonstration(const std::string& path);
Demonstration parse_demonstration(const Json& json, const std::string& where);
Json to_json(const Demonstration& demonstration);

Json to_json(const Box& box);
Json to_json(const Vec3& v);

// $COGIL_DATA/<relative> when COGIL_DATA is set, else the source tree's data/<relative>.
std::string data_path(const std::string& relative);

}  // namespace cogil
