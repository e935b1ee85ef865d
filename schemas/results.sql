-- The SSSP results database, schema version 3 (PRAGMA user_version; docs/sweep.md).
-- Every table sssp writes is here, the analysis tables included; applied by
-- every command that writes a database; every statement is idempotent.
-- Older databases are brought to this schema by the first command that
-- writes them (sweep/store/schema_migration.h): schema 1 (sssp 0.1.0:
-- user_version 0 with a `cases` table) is converted in place after a backup
-- copy beside it; schema 2 (sssp 0.2.0, and the columns it gained after its
-- release: studies.warm_start, writers.pid_start) is migrated in one
-- transaction, each of these tables rebuilt as written here with its rows kept.
--
-- PRAGMA application_id = 1397969744 (0x53535350, "SSSP" in ASCII) marks the
-- file as ours; it is set before anything else when a database is created,
-- and on the first write of one from sssp 0.2.0 or before (which set none,
-- and are told by their schema instead). A non-empty SQLite file that is
-- neither (another application's database) is refused, read or write, and
-- left as it is (exit 5).
--
-- A study stores its base case once (studies.base_input). Each case is one
-- row of the study's own table study_<canonical name>, created when the
-- study is registered:
--
--   case_index INTEGER PRIMARY KEY  -- position in the study's expansion
--   identity   TEXT UNIQUE          -- CaseIdentity: FNV-1a of the canonical inputs
--   role TEXT                       -- the case's part in its design (CaseRole), NULL for none:
--                                   --   'base', 'minus', 'plus' (one at a time), 'sample_a',
--                                   --   'sample_b', 'sample_ab' (saltelli), 'optimizer' (an
--                                   --   optimizer's evaluation)
--   role_variable TEXT              -- the variable a minus/plus case moves, i of a sample_ab case
--   "<variable>" REAL ...           -- one column per study variable, in its unit
--   status TEXT                     -- pending, converged, failed
--   failure_code, failure_message TEXT
--   iterations, rhs_evaluations, integration_steps INTEGER, wall_s REAL  -- counters
--   inputs TEXT                     -- JSON object: element -> value where the case
--                                   -- differs from the base ("orbiter.C(103)": 30000); NULL: none
--   claim INTEGER                   -- writers.writer_id holding the pending case
--   "<metric>" REAL ...             -- one column per metric, added as the engine first reports it
--   optimizer_start INTEGER         -- role 'optimizer' only (NULL elsewhere): the optimizer's
--   optimizer_iteration INTEGER     -- start and iteration; added to a study's table by the
--                                   -- optimizer when it first stores an evaluation
--
-- Non-finite metrics are NULL. A metric named like a variable is stored as
-- metric_<name>; metric_columns maps every metric to its column, in the
-- engine's order.

CREATE TABLE IF NOT EXISTS studies (
  study_id        INTEGER PRIMARY KEY,
  name            TEXT NOT NULL UNIQUE,  -- as the study file gives it
  canonical_name  TEXT NOT NULL UNIQUE,  -- lower case, [^a-z0-9] as '_': the table's name
  table_name      TEXT NOT NULL UNIQUE,  -- study_<canonical_name>
  definition      TEXT NOT NULL,  -- the study document as read (JSON)
  definition_hash TEXT NOT NULL,  -- digest of mode, budget, variables and case identities
  definition_key  TEXT NOT NULL DEFAULT '',  -- StudyKey: what places the cases (resume without expanding)
  mode            TEXT NOT NULL,  -- 'synthesis' or 'trajectory'
  variables       TEXT NOT NULL,  -- JSON array of the variable names (= columns), in study order
  base_input      TEXT NOT NULL,  -- the base case as a JSON case
  base_identity   TEXT NOT NULL,  -- CaseIdentity of the base case
  engine_version  TEXT NOT NULL,  -- the sssp version whose engine evaluated every stored case
  shard_index     INTEGER,        -- I of `--shard I/N`: this database holds that shard's cases only;
  shard_count     INTEGER,        -- N; both NULL for the whole study (docs/sweep.md, Shards)
  warm_start      TEXT,           -- 'base': every case started from the base case's converged
                                  -- state (docs/sweep.md, Warm starts); NULL: cold, the default
  -- Provenance of the latest run.
  sssp_version    TEXT,
  sssp_commit     TEXT,
  build_type      TEXT,
  compiler        TEXT,
  host            TEXT,
  threads         INTEGER,
  ranks           INTEGER,
  started         TEXT,
  finished        TEXT,
  created         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  updated         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  status          TEXT NOT NULL DEFAULT 'pending'  -- pending, running, complete, interrupted
);

CREATE TABLE IF NOT EXISTS metric_columns (
  study_id    INTEGER NOT NULL REFERENCES studies (study_id),
  position    INTEGER NOT NULL,  -- order of first appearance: the engine's metric order
  metric      TEXT NOT NULL,     -- carries its unit: glow_lb, final_altitude_ft
  column_name TEXT NOT NULL,     -- the metric, or metric_<metric> where a variable has its name
  PRIMARY KEY (study_id, metric)
) WITHOUT ROWID;

-- The shard databases `sssp db merge` copied into this study, with the
-- provenance of each shard's latest run (the merged study's own provenance
-- columns are those of the first shard).
CREATE TABLE IF NOT EXISTS merged_shards (
  study_id       INTEGER NOT NULL REFERENCES studies (study_id),
  source         TEXT NOT NULL,     -- the shard database as the merge was given it
  shard_index    INTEGER,           -- NULL: a whole-study database
  shard_count    INTEGER,
  cases          INTEGER NOT NULL,  -- its finished cases
  copied         INTEGER NOT NULL,  -- of them, copied by the latest merge (the others were here)
  engine_version TEXT NOT NULL,
  sssp_commit    TEXT,
  build_type     TEXT,
  compiler       TEXT,
  host           TEXT,
  threads        INTEGER,
  ranks          INTEGER,
  started        TEXT,
  finished       TEXT,
  merged         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (study_id, source)
) WITHOUT ROWID;

-- Every process that wrote a study: its lease on the cases it claimed lives
-- while its heartbeat is fresh (120 s), on every host; on its own host it
-- ends sooner, once its pid is gone or names a process with another start
-- time (a reused pid).
CREATE TABLE IF NOT EXISTS writers (
  writer_id   INTEGER PRIMARY KEY,
  study_id    INTEGER NOT NULL REFERENCES studies (study_id),
  host        TEXT NOT NULL,
  pid         INTEGER NOT NULL,
  started     TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  heartbeat_s REAL NOT NULL,  -- unix time of the last commit
  finished    TEXT,           -- NULL while it runs (or after it died)
  pid_start   INTEGER         -- start of pid: field 22 of /proc/PID/stat (clock ticks since
                              -- boot); NULL where unknown (no /proc, sssp 0.2.0)
);

-- What wrote this file: 'written_by' is the sssp version that last opened it
-- for writing (named when a newer schema is refused).
CREATE TABLE IF NOT EXISTS database_info (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;

-- The result of an optimize study (docs/optimize.md), replaced by every run
-- that ends: the optimum (its case_index, variables, objective), each start's
-- end and reason, and every constraint's value, margin and whether it is
-- active, as one JSON document. The evaluations themselves are the study's
-- cases of role 'optimizer' (columns optimizer_start, optimizer_iteration).
CREATE TABLE IF NOT EXISTS optimizer_results (
  study_id INTEGER PRIMARY KEY REFERENCES studies (study_id),
  result   TEXT NOT NULL,  -- JSON: {"found", "case_index", "values", "objective", "starts", ...}
  updated  TEXT NOT NULL
);

-- The analysis tables: what `sssp sensitivity` computed of a study, replaced
-- for that study by each run of it (docs/sensitivity.md).

-- One-at-a-time derivatives of each metric in each variable.
CREATE TABLE IF NOT EXISTS sensitivities (
  study_id          INTEGER NOT NULL REFERENCES studies (study_id),
  study             TEXT NOT NULL,
  metric            TEXT NOT NULL,
  variable          TEXT NOT NULL,
  base_value        REAL,
  step              REAL,
  base_metric       REAL,
  derivative        REAL,
  elasticity        REAL,
  forward           REAL,
  backward          REAL,
  second_derivative REAL,
  flag              TEXT NOT NULL,
  tolerance         REAL NOT NULL,
  computed          TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (study_id, metric, variable)
) WITHOUT ROWID;

-- Exchange ratios of a metric between two variables of a one-at-a-time study.
CREATE TABLE IF NOT EXISTS exchange_ratios (
  study_id     INTEGER NOT NULL REFERENCES studies (study_id),
  study        TEXT NOT NULL,
  metric       TEXT NOT NULL,
  of_variable  TEXT NOT NULL,
  per_variable TEXT NOT NULL,
  ratio        REAL,
  flag         TEXT NOT NULL,
  computed     TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (study_id, metric, of_variable, per_variable)
) WITHOUT ROWID;

-- Sampled sensitivities of a Latin hypercube, Sobol-sequence or saltelli study.
CREATE TABLE IF NOT EXISTS sample_sensitivities (
  study_id INTEGER NOT NULL REFERENCES studies (study_id),
  study    TEXT NOT NULL,
  design   TEXT NOT NULL,
  metric   TEXT NOT NULL,
  variable TEXT NOT NULL,
  samples  INTEGER NOT NULL,
  pearson  REAL,
  spearman REAL,
  src      REAL,
  prcc     REAL,
  r2       REAL,
  computed TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (study_id, metric, variable)
) WITHOUT ROWID;

-- Sobol indices of a saltelli study, with their bootstrap intervals.
CREATE TABLE IF NOT EXISTS sobol_indices (
  study_id         INTEGER NOT NULL REFERENCES studies (study_id),
  study            TEXT NOT NULL,
  metric           TEXT NOT NULL,
  variable         TEXT NOT NULL,
  groups           INTEGER NOT NULL,
  first_order      REAL,
  first_order_low  REAL,
  first_order_high REAL,
  total            REAL,
  total_low        REAL,
  total_high       REAL,
  confidence       REAL NOT NULL,
  bootstrap        INTEGER NOT NULL,
  bootstrap_seed   INTEGER NOT NULL,
  computed         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (study_id, metric, variable)
) WITHOUT ROWID;
