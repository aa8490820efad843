// `generate serve`: the studio, a page and a JSON API over editing sessions (docs/api.md).
#pragma once
#include <string>

struct ServeSettings {
  std::string kb_path;
  std::string host = "127.0.0.1";
  int port = 8080;  ///< 0: any free port (printed).
  std::string scenes_dir = "out/studio";
  std::string page_dir;  ///< Empty: the page the build made.
  int engines = 2;
  double rate = 100;      ///< Requests per second per client (0: no limit).
  double heavy_rate = 1;  ///< Generated samples and previews per second per client (0: no limit).
  int threads = 16;  ///< Requests served at once (a browser keeps several connections open).
  bool quiet = false;
};

/// Runs the server until SIGINT or SIGTERM. Exit codes: 0 stopped by a signal; 1 the KB, the
/// scenes folder or the address could not be used; 2 bad flags.
int runServe(const ServeSettings& settings);
