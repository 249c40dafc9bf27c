// Elites to video: replay each selected genome, check it against its stored result, render the
// replay headless and write MP4 videos and a PNG poster.
//
//   replay (every core) -> one render thread (OSMesa) -> ffmpeg (its own process) -> .mp4
//                                                    \-> final frame of each -> poster .png
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/dart/dart_backend.h"
#include "engine/evaluation.h"
#include "engine/mujoco_model.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/replay.h"
#include "tasks/run/elite_selection.h"
#include "tasks/run/run_config.h"

namespace ruda {

struct RenderSettings {
  int width = 640, height = 480;  // even, 16..4096
  int fps = 30;                   // 1..120
  double seconds = 3.0;           // clip length per behaviour, (0, 60]; past the 3 s episode the
                                  // controller keeps running
  RenderQuality quality;          // standard: shadows, no anti-aliasing
  bool trace = true;              // the torso's path drawn on the floor
  bool montage = false;           // one video with every behaviour in turn
  int threads = 0;                // replay threads; 0: every core
  std::string engine = "mujoco";  // the engine the replays run on: mujoco or dart (a run's own)
  DartOptions dart;               // on DART: the detector and floor (the timestep is the model's)

  // throws std::invalid_argument naming the option that is out of range
  void validate() const;
  int frames() const;  // fps x seconds, rounded
};

// one behaviour to render: the genome, what the caption says, and the stored result the replay
// must reproduce (none for a bare genome file)
struct RenderItem {
  Genome genome;
  std::string name;                                        // file stem, e.g. "elite-12"
  std::string label;                                       // the poster's short label
  std::vector<std::pair<std::string, std::string>> lines;  // caption: title, value
  std::optional<Pose> stored_final_pose;
};

struct RenderOutputs {
  std::vector<std::string> videos;
  std::string poster;
  int frames = 0;  // written, over every video
};

// where the files go: `out` ending in .mp4 is the one video (one behaviour, or --montage) with
// its poster beside it (.png); anything else is a folder (made if missing) holding NAME.mp4 per
// behaviour or montage.mp4, and poster.png. throws std::invalid_argument for one .mp4 and
// several separate videos; std::runtime_error when an output exists and overwrite is false, and
// when the folder is a symbolic link (ruda writes only where the path says, never through a link)
RenderOutputs plan_render_outputs(const std::string& out, const std::vector<RenderItem>& items,
                                  bool montage, bool overwrite = false);

// the elites `selection` names in the run folder dir (its config.json and archive/), with
// captions; *config is the run's (its model resolved: what to replay with, on which engine).
// throws std::runtime_error / std::invalid_argument for a folder without an archive or a bad
// selection
std::vector<RenderItem> render_items_from_run(const std::string& dir,
                                              const EliteSelection& selection, std::uint64_t seed,
                                              RunConfig* config);

// the genomes of a genome file (engine/genome_file.h), named after the file
std::vector<RenderItem> render_items_from_genomes(const std::string& path,
                                                  const std::vector<Genome>& genomes);

// replays every item on settings.engine, on every core; each must reproduce its stored result
// bit for bit (throws std::runtime_error naming the first that does not)
std::vector<Replay> replay_render_items(const mjModel* m, const std::vector<RenderItem>& items,
                                        const RenderSettings& settings);

// replays, checks and renders every item into the planned outputs. progress(frames done,
// frames in all) is called from this thread. throws std::runtime_error when a replay does not
// reproduce its stored result (nothing is written then), and RenderError / VideoError from
// rendering or encoding (finished videos stay; the one being written is removed)
RenderOutputs render_elites(const mjModel* m, const std::vector<RenderItem>& items,
                            const RenderSettings& settings, const RenderOutputs& planned,
                            const std::function<void(int, int)>& progress = {});

}  // namespace ruda
