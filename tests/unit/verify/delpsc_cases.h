// Real DelPSC meshes of the generated fixtures (tests/fixtures/generated), the
// starting point of the checker tests' mutations.
#pragma once

#include <string>

#include "fixtures.h"

namespace delpsc::testing {

// The fixture `name` (e.g. "box", "multi-volume-3") meshed by DelPSC at lambda_rel.
Case delpsc_case(const std::string& name, double lambda_rel);

// The first mesh vertex of point dimension d used by a cell of that dimension, or -1.
int vertex_of_dimension(const StratifiedMesh& m, int d);

}  // namespace delpsc::testing
