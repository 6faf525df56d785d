// adaptive_shards.h: a sharded adaptive batch — each shard runs its part of every round, and before a
// round reads the earlier rounds' runs of the other shards from their folders (--shard-dirs).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "eval/rows.h"

namespace hop {

/// Refuses (UsageError) a `--shard-dirs` that has no "%K", or whose own shard's folder is not --out;
/// and an adaptive batch split into shards without it (its rounds need every shard's earlier runs).
void check_shard_dirs(const BatchPlan& plan, const BatchOptions& opt);

/// The rows of runs of other shards (`runs`, none of them this shard's), read from those shards'
/// folders: the journal of a shard still running (a record being written is skipped), runs.csv of a
/// finished one — only from a folder whose journal or manifest names this config and that shard.
/// Polls until every row is there; on a stop (`stop` true) or after `dirs.wait_s` seconds it says on
/// stderr which shard it waited for and returns false. `what` names the wait ("round 3").
bool read_other_shards(const BatchPlan& plan, const Shard& shard, const ShardDirs& dirs,
                       const std::string& config_hash, const std::vector<std::int64_t>& runs,
                       const std::string& what, const std::function<bool()>& stop,
                       std::map<std::int64_t, RunRow>& rows);

}  // namespace hop
