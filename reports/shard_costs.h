// Shards balanced by what their cases cost on an earlier night, so that the
// slowest shard (which a sharded night waits for) is not much slower than
// the others.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "reports/manifest.h"

namespace delpsc {

using RunCosts = std::map<std::string, double>;  // run id (case_id) -> seconds

// The seconds each run took in `path`: a history.json (its latest night) or
// a night's results.json. Throws InputError (rule shard-costs) when the file
// is neither.
RunCosts read_run_costs(const std::string& path);

// Slice i of n (shard = {i, n}) of `cases`, chosen longest first: each case
// goes to the slice with the least cost so far (ties: the lower slice, then
// manifest order). A case costs the sum of its runs; a run the costs do not
// know counts as the median of the known ones (1 s when none is). The slice
// keeps manifest order.
std::vector<CorpusCase> balanced_slice(const std::vector<CorpusCase>& cases, std::array<int, 2> shard,
                                       const RunCosts& costs);

}  // namespace delpsc
