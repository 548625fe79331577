// Provokers of the finding kinds: for each registered kind, a function that
// builds a mesh (mostly a mutated DelPSC mesh) and returns verify's report on
// it, which must contain that kind (test_finding_kinds.cpp). One file per
// group: provokers_mesh.cpp (vertices, manifold, boundary, topology, quality),
// provokers_tbp.cpp (tbp).
#pragma once

#include <functional>
#include <map>
#include <string>

#include "fixtures.h"
#include "verify/verify.h"

namespace delpsc::testing {

using Provoker = std::function<VerifyReport()>;
using ProvokerTable = std::map<std::string, Provoker>;

ProvokerTable mesh_provokers();
ProvokerTable tbp_provokers();

// Every provoker, by kind.
const ProvokerTable& provokers();

// verify_mesh on c with the given checks (every finding listed).
VerifyReport judge(const Case& c, std::vector<std::string> checks);

}  // namespace delpsc::testing
