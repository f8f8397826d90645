// The field section of the parameters (core/param_section.hpp): the keys of FieldGeometry
// (core/field.hpp) in metres, their defaults (Division A, data/params/field-a.json), the rules
// between them (a goal no wider than the field), and the field of a --division: A, B
// (data/params/field-b.json) or a venue's field file of the same keys. Both divisions' files are
// compiled in.
#pragma once

#include <string>

#include "ssltool/core/field.hpp"
#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The field section; its defaults are Division A's field.
const ParamSection<FieldGeometry>& fieldParamsSection();

/// The field of `division`: "A" or "a", "B" or "b", else the path of a field JSON file (every key
/// of the field section), validated.
/// @throws InputError naming --division, the file, the key and the value.
FieldGeometry divisionField(const std::string& division);

}  // namespace ssl
