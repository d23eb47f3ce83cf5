// `bdlc render`: load a scene, render it with the chosen method, write the
// image (EXR, optional PNG preview) and statistics.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "proto/tls.h"

namespace bdlc {

struct RenderCommandOptions {
  std::string scene;  // empty: the built-in scene
  std::vector<std::string> configs;
  std::vector<std::string> sets;  // key=value
  std::map<std::string, std::string> defines;
  std::string output = "render.exr";
  std::optional<std::string> method;
  std::optional<std::string> resolution;  // WxH
  std::optional<int> spp, threads, max_depth;
  std::optional<std::string> vpls, eye_paths, error, max_cut;  // as typed: validated by settings
  std::optional<uint64_t> seed;
  std::string stats_path;
  // Lightcut methods: an EXR of each pixel's summed cut size (its pairs
  // evaluated), the same value in R, G and B; empty: none.
  std::string cuts_output;
  bool png = false;
  bool progress = true;  // the tile progress bar (or its log lines)
  bool lenient = false;
  int workers = 0;  // > 0: render through that many local bdlc-worker processes
  int lease_seconds = 30;  // with workers: a tile's lease without renewal
  std::string journal;     // directory of the tile journal; empty: none
  std::string preview;     // refreshed image of the finished tiles; empty: none
  double preview_seconds = 3;  // at most one preview this often
  bool resume = false;     // continue the journal's render
  // `bdlc coordinator`: serve the frame to workers that join from elsewhere.
  bool serve = false;
  std::string listen = "127.0.0.1:50051";
  std::string token;         // read from --token-file; empty: no token (loopback only)
  std::string address_file;  // where to write the address listened on
  TlsFiles tls;              // --tls-cert, --tls-key, --tls-client-ca
};

// Returns the process exit code; throws InputError for bad input.
int RunRender(const RenderCommandOptions& options);

}  // namespace bdlc
