// Reader and writer of the `.psc.json` format (shared/psc-format.md §1).
#pragma once

#include <string>

#include "psc/psc.h"

namespace delpsc {

// Parses text into a Psc, checking the JSON's shape (types, required keys,
// the format tag and version). Rule checks are validate()'s job.
// Throws InputError naming `source` (a file name, for messages).
Psc parse_psc_json(const std::string& text, const std::string& source = "<string>");

// Reads a file and parses it. Throws InputError when unreadable or malformed.
Psc read_psc_json(const std::string& path);

// Deterministic text: same Psc, same bytes. Coordinates round-trip exactly.
std::string psc_to_json_text(const Psc& psc);

// Writes atomically (a temporary file renamed into place).
void write_psc_json(const Psc& psc, const std::string& path);

}  // namespace delpsc
