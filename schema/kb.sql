-- The knowledge base (KB): the one definition of its tables. kbuild creates a KB by running
-- this file in a fresh SQLite database; every reader checks PRAGMA user_version against the
-- version it was built for and refuses any other. Change a table: bump the version.
-- docs/kb_schema.md explains each table. Lengths are metres, areas square metres, in a
-- model's canonical frame (+Z up, front towards -Y, origin at the bottom centre).
PRAGMA user_version = 1;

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
  category_how     TEXT NOT NULL,   -- override, curated, wordnet, catalog, unknown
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
  triangle_count   INTEGER NOT NULL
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
  file    TEXT NOT NULL,
  entry   TEXT NOT NULL,
  line    INTEGER NOT NULL,
  message TEXT NOT NULL,
  skipped INTEGER NOT NULL
);
