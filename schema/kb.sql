-- The knowledge base (KB): the one definition of its tables. kbuild creates a KB by running
-- this file in a fresh SQLite database; every reader checks PRAGMA user_version against the
-- version it was built for and refuses any other. Change a table: bump the version.
-- docs/kb_schema.md explains each table. Lengths are metres, areas square metres, in a
-- model's canonical frame (+Z up, front towards -Y, origin at the bottom centre).
PRAGMA user_version = 3;

-- Build facts: project_version, built_at (UTC, ISO 8601), options (JSON), model_store.
CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);

-- The taxonomy: a tree rooted at 'object'. origin is 'curated' (data/taxonomy.tsv) or
-- 'wordnet' (added under a curated ancestor through WordNet hypernyms).
CREATE TABLE categories (
  name    TEXT PRIMARY KEY,
  parent  TEXT REFERENCES categories(name),
  wordnet TEXT NOT NULL DEFAULT '',
  origin  TEXT NOT NULL,
  depth   INTEGER NOT NULL
);

-- Other names of a category ('couch' for 'sofa').
CREATE TABLE category_synonyms (
  synonym  TEXT PRIMARY KEY,
  category TEXT NOT NULL REFERENCES categories(name)
);

-- One row per imported model. Lists (tags, colours, materials) are JSON arrays of strings.
CREATE TABLE models (
  id               TEXT PRIMARY KEY,
  name             TEXT NOT NULL,
  category         TEXT NOT NULL REFERENCES categories(name),
  category_how     TEXT NOT NULL,   -- override, curated, shape, wordnet, catalog, unknown
  catalog_category TEXT NOT NULL DEFAULT '',
  tags             TEXT NOT NULL DEFAULT '[]',
  creator          TEXT NOT NULL DEFAULT '',
  license          TEXT NOT NULL DEFAULT '',
  source           TEXT NOT NULL,   -- sh3f, folder, procedural
  source_path      TEXT NOT NULL,
  content_hash     TEXT NOT NULL,   -- of every input byte the row was derived from
  width_m          REAL NOT NULL,   -- extent along X
  depth_m          REAL NOT NULL,   -- extent along Y
  height_m         REAL NOT NULL,   -- extent along Z
  elevation_m      REAL NOT NULL DEFAULT 0,
  door_or_window   INTEGER NOT NULL DEFAULT 0,
  wall_piece       INTEGER NOT NULL DEFAULT 0,
  attachment       TEXT NOT NULL,   -- bottom, top, front, back, left, right
  colours          TEXT NOT NULL DEFAULT '[]',
  materials        TEXT NOT NULL DEFAULT '[]',
  mesh_path        TEXT NOT NULL,   -- GLB, relative to the KB file's folder
  bbox_min_x REAL NOT NULL, bbox_min_y REAL NOT NULL, bbox_min_z REAL NOT NULL,
  bbox_max_x REAL NOT NULL, bbox_max_y REAL NOT NULL, bbox_max_z REAL NOT NULL,
  triangle_count   INTEGER NOT NULL,
  -- The category the name gave (before the check against the priors below), and the check:
  -- fit is '' (unchecked: no corpus prior), 'ok', 'recategorised' (category was changed from
  -- named_category) or 'kept out' (too big, too small or hung where the category never
  -- hangs: never selected); fit_note says why.
  named_category   TEXT NOT NULL DEFAULT '',
  fit              TEXT NOT NULL DEFAULT '',
  fit_note         TEXT NOT NULL DEFAULT '',
  -- The mesh repair at import (schema 3): triangles as loaded (triangle_count is after the
  -- repair), vertices welded, degenerate and duplicate faces dropped, faces flipped to agree
  -- with their component, non-manifold faces kept as separate geometry.
  source_triangle_count INTEGER NOT NULL DEFAULT 0,
  vertices_welded       INTEGER NOT NULL DEFAULT 0,
  faces_dropped         INTEGER NOT NULL DEFAULT 0,
  faces_flipped         INTEGER NOT NULL DEFAULT 0,
  nonmanifold_faces     INTEGER NOT NULL DEFAULT 0,
  -- The decimated collision mesh (GLB, relative to the KB file's folder) of a heavy model,
  -- '' when the mesh serves itself; collision_triangle_count is that of the mesh collision
  -- tests use (triangle_count when there is no separate one).
  collision_mesh_path      TEXT NOT NULL DEFAULT '',
  collision_triangle_count INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX models_by_category ON models(category);
CREATE INDEX models_by_hash ON models(content_hash);

-- Support surfaces of a model, ordered from the bottom (surface_order 0 is the lowest).
-- clearance_m is NULL when the surface is open above; polygon is JSON [[x, y], ...], CCW.
CREATE TABLE model_surfaces (
  model_id      TEXT NOT NULL REFERENCES models(id),
  surface_order INTEGER NOT NULL,
  height_m      REAL NOT NULL,
  area_m2       REAL NOT NULL,
  clearance_m   REAL,
  interior      INTEGER NOT NULL,
  polygon       TEXT NOT NULL,
  PRIMARY KEY (model_id, surface_order)
);

-- Keyword search over models. 'lineage' holds the category and all its ancestors.
CREATE VIRTUAL TABLE model_search USING fts5(
  id UNINDEXED, name, category, lineage, tags, colours, materials,
  tokenize = 'porter unicode61'
);

-- Provenance: every input the KB was built from.
CREATE TABLE inputs (
  path         TEXT PRIMARY KEY,
  kind         TEXT NOT NULL,       -- sh3f, folder, procedural
  content_hash TEXT NOT NULL,
  models       INTEGER NOT NULL,    -- imported from it
  skipped      INTEGER NOT NULL     -- left out because of a problem
);

-- What the import reported: problems (skipped = 1 when a model was left out) and notes such
-- as names the curated taxonomy did not know (skipped = 0).
CREATE TABLE import_issues (
  stage   TEXT NOT NULL,   -- models (kbuild models) or corpus (kbuild build)
  file    TEXT NOT NULL,
  entry   TEXT NOT NULL,
  line    INTEGER NOT NULL,
  message TEXT NOT NULL,
  skipped INTEGER NOT NULL
);

-- ---------------------------------------------------------------------------------------
-- Spatial priors mined from scene corpora (kbuild build). Observations are stored at the
-- category the corpus gave (after mapping to the taxonomy); queries aggregate over the
-- taxonomy and back off to a parent category when a category has fewer than k observations.
-- ---------------------------------------------------------------------------------------

-- Provenance of every corpus input: reader, content hash and what was read or skipped.
CREATE TABLE corpus_inputs (
  path              TEXT PRIMARY KEY,
  reader            TEXT NOT NULL,   -- stanford-ssg, sh3d, procthor, scene-json
  content_hash      TEXT NOT NULL,
  scenes            INTEGER NOT NULL,
  objects           INTEGER NOT NULL,
  support_relations INTEGER NOT NULL,
  skipped           INTEGER NOT NULL
);

-- The merge state of the priors (`kbuild build --add`): the lines of the build's partial
-- (docs/tools.md), in order. Not priors: the runtime never reads it and `kbuild dump` leaves
-- it out.
CREATE TABLE corpus_state (
  line INTEGER PRIMARY KEY,
  text TEXT NOT NULL
);

-- Scene types and how many scenes of each the corpora hold ('unknown' included).
CREATE TABLE scene_types (
  name   TEXT PRIMARY KEY,
  scenes INTEGER NOT NULL
);

-- P_occ(C | S): scenes of type S holding at least one C, and all instances of C in them.
CREATE TABLE occurrence (
  scene_type TEXT NOT NULL,
  category   TEXT NOT NULL,
  scenes     INTEGER NOT NULL,
  instances  INTEGER NOT NULL,
  PRIMARY KEY (scene_type, category)
);

-- Count distribution: scenes of type S with exactly n instances of C (n >= 1).
CREATE TABLE object_counts (
  scene_type TEXT NOT NULL,
  category   TEXT NOT NULL,
  n          INTEGER NOT NULL,
  scenes     INTEGER NOT NULL,
  PRIMARY KEY (scene_type, category, n)
);

-- One row per (child, parent, surface, attachment, scene type) with its count: the basis of
-- P_support(C_p | C_c), P_surf_sup(s | C_c) and P_surf_att(s | C_c). parent is a category or
-- 'floor', 'wall', 'ceiling'. surface is the parent surface feature: 'up-exterior',
-- 'up-interior' (upward, covered by the parent, e.g. a shelf), 'down', 'vertical'.
-- attachment is the child's side touching the parent: bottom, top, front, back, left, right.
CREATE TABLE support_observations (
  child      TEXT NOT NULL,
  parent     TEXT NOT NULL,
  surface    TEXT NOT NULL,
  attachment TEXT NOT NULL,
  scene_type TEXT NOT NULL,
  count      INTEGER NOT NULL,
  PRIMARY KEY (child, parent, surface, attachment, scene_type)
);

-- Children per parent instance: how many parents of category P carried exactly n children of
-- category C (n >= 0 counts parents of P in scenes where C occurs on some P).
CREATE TABLE child_counts (
  parent  TEXT NOT NULL,
  child   TEXT NOT NULL,
  n       INTEGER NOT NULL,
  parents INTEGER NOT NULL,
  PRIMARY KEY (parent, child, n)
);

-- Relative-position samples for P_relpos: obj's bottom centre in ref's frame (x right, y
-- back, z up from ref's bottom; metres) and obj's yaw relative to ref (radians, (-pi, pi]).
-- relation: 'child_parent' (ref supports obj) or 'sibling' (same support parent).
CREATE TABLE relpos_samples (
  obj        TEXT NOT NULL,
  ref        TEXT NOT NULL,
  scene_type TEXT NOT NULL,
  relation   TEXT NOT NULL,
  x_m        REAL NOT NULL,
  y_m        REAL NOT NULL,
  z_m        REAL NOT NULL,
  theta_rad  REAL NOT NULL
);
CREATE INDEX relpos_by_key ON relpos_samples(obj, ref, relation);

-- Kernel bandwidths for the KDE over relpos_samples per (obj, ref, relation), all scene
-- types together (Scott's rule on x, y and on theta, with floors).
CREATE TABLE relpos_bandwidth (
  obj           TEXT NOT NULL,
  ref           TEXT NOT NULL,
  relation      TEXT NOT NULL,
  n             INTEGER NOT NULL,
  bandwidth_m   REAL NOT NULL,
  bandwidth_rad REAL NOT NULL,
  PRIMARY KEY (obj, ref, relation)
);

-- Size distribution per category from corpus objects (source 'corpus') and from the model
-- library (source 'models'): means of each extent and percentiles of the largest extent.
CREATE TABLE sizes (
  category   TEXT NOT NULL,
  source     TEXT NOT NULL,
  n          INTEGER NOT NULL,
  width_m    REAL NOT NULL,
  depth_m    REAL NOT NULL,
  height_m   REAL NOT NULL,
  largest_p10 REAL NOT NULL,
  largest_p40 REAL NOT NULL,
  largest_p50 REAL NOT NULL,
  largest_p60 REAL NOT NULL,
  largest_p90 REAL NOT NULL,
  PRIMARY KEY (category, source)
);

-- Co-occurrence: scenes holding both a and b (a < b).
CREATE TABLE cooccurrence (
  a      TEXT NOT NULL,
  b      TEXT NOT NULL,
  scenes INTEGER NOT NULL,
  PRIMARY KEY (a, b)
);

-- Grounding of spatial words: for each relation of the vocabulary (docs/metrics), over
-- sibling pairs in the corpora for which the relation's predicate holds, the number of pairs
-- and the distribution of the horizontal gap between their footprints.
CREATE TABLE relation_stats (
  relation   TEXT PRIMARY KEY,
  pairs      INTEGER NOT NULL,
  gap_p10_m  REAL NOT NULL,
  gap_p50_m  REAL NOT NULL,
  gap_p90_m  REAL NOT NULL
);

-- Rooms per scene type, over corpus scenes with a floor outline (2 to 200 m2): the floor
-- area's 10th, 50th and 90th percentiles, the median share of the floor under floor-standing
-- objects (flat coverings left out) and the median number of them per m2. Layout sizes rooms
-- from it. Added without a schema version change: readers treat a KB without it as having
-- no room statistics.
CREATE TABLE room_stats (
  scene_type          TEXT PRIMARY KEY,
  rooms               INTEGER NOT NULL,
  area_p10_m2         REAL NOT NULL,
  area_p50_m2         REAL NOT NULL,
  area_p90_m2         REAL NOT NULL,
  coverage_p50        REAL NOT NULL,
  objects_per_m2_p50  REAL NOT NULL
);
