#include "tasks/explore/run_page.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>

#include "engine/mujoco_model.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/util/atomic_file.h"
#include "engine/util/csv_table.h"
#include "engine/util/file_read.h"
#include "tasks/explore/descriptor_projection.h"
#include "tasks/explore/js_literal.h"
#include "tasks/explore/page_assets.h"
#include "tasks/hexapod/hexapod_scorer.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// rows ordered by score, best first; NaN last; ties: lower row first
std::vector<std::size_t> rows_by_score(std::vector<std::size_t> rows,
                                       const std::vector<double>& scores) {
  std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
    const double sa = scores[a], sb = scores[b];
    if (std::isnan(sb)) return !std::isnan(sa);
    if (std::isnan(sa)) return false;
    return sa > sb;
  });
  return rows;
}

// a JSON file read back and written compactly with sorted keys ({} when missing or malformed:
// the page shows what it has)
std::string json_file_literal(const fs::path& path) {
  const auto text = read_file_if_readable(path.string());
  if (!text) return "{}";
  const auto j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return "{}";
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// every numeric column of progress.csv, by name, in file order
std::string progress_literal(const fs::path& path) {
  const CsvTable t = read_csv(path.string());
  std::string names = "[", columns = "{";
  bool first = true;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (!t.is_numeric(i)) continue;
    if (!first) names += ',', columns += ',';
    first = false;
    names += js_string(t.columns[i]);
    columns += js_string(t.columns[i]) + ":" + js_numbers(t.numbers(i));
  }
  return "{\"names\":" + names + "],\"rows\":" + std::to_string(t.rows.size()) +
         ",\"columns\":" + columns + "}}";
}

// feature block [offset, offset + width) of every elite, row after row
std::vector<double> feature_block(const ArchiveRecords& a, int offset, int width) {
  std::vector<double> out;
  out.reserve(a.elites.size() * static_cast<std::size_t>(width));
  for (const auto& e : a.elites)
    for (int k = 0; k < width; ++k) out.push_back(e.features[offset + k]);
  return out;
}

void write_page_file(const fs::path& dir, const std::string& name, const std::string& text) {
  write_file_atomically((dir / name).string(), text);
}

}  // namespace

std::vector<std::size_t> run_page_video_rows(const ArchiveRecords& archive,
                                             const std::vector<double>& task_scores, int k) {
  if (k <= 0) return {};
  const std::size_t n = archive.elites.size(), count = static_cast<std::size_t>(k);
  std::vector<std::size_t> all(n), buffer;
  std::iota(all.begin(), all.end(), 0);
  for (std::size_t i = 0; i < n; ++i)
    if (archive.in_buffer[i]) buffer.push_back(i);
  std::vector<std::size_t> rows = rows_by_score(all, task_scores);
  rows.resize(std::min(rows.size(), count));
  const std::vector<std::size_t> best_buffer = rows_by_score(buffer, task_scores);
  for (std::size_t i = 0; i < best_buffer.size() && i < count; ++i) {
    if (std::find(rows.begin(), rows.end(), best_buffer[i]) == rows.end())
      rows.push_back(best_buffer[i]);
  }
  return rows;
}

RunPageData run_page_data(const RunRecord& record, const std::vector<std::size_t>& video_rows,
                          const std::string& video_note, const std::string& back_link) {
  const std::string& run_dir = record.dir;
  const fs::path dir(run_dir);
  const ArchiveRecords& a = record.archive;
  const DescriptorProjection projection = project_descriptors(a.descriptors);
  const std::size_t n = a.elites.size();

  std::vector<double> x(n), y(n), fitness(n), buffer(n), ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = projection.points(static_cast<Eigen::Index>(i), 0);
    y[i] = projection.points(static_cast<Eigen::Index>(i), 1);
    fitness[i] = a.elites[i].fitness;
    buffer[i] = a.in_buffer[i] ? 1 : 0;
    ids[i] = static_cast<double>(a.elites[i].id);
  }
  std::string videos = "{";
  for (std::size_t k = 0; k < video_rows.size(); ++k) {
    if (k) videos += ',';
    const std::string row = std::to_string(video_rows[k]);
    videos += js_string(row) + ":" + js_string("videos/elite-" + row + ".mp4");
  }
  videos += "}";
  const std::string name = dir.lexically_normal().filename().empty()
                               ? dir.lexically_normal().parent_path().filename().string()
                               : dir.lexically_normal().filename().string();

  // no folder name in the comment: a line break in it would end the comment (the name is data,
  // run_dir below)
  std::string js = "// written by ruda explore\nwindow.RUDA_DATA = {\n";
  js += "\"kind\":\"run\",\n\"name\":" + js_string(name) + ",\n";
  js += "\"run_dir\":" + js_string(run_dir) + ",\n";
  js += "\"task\":" + js_string(record.config.task) + ",\n";
  js += "\"variant\":" + js_string(record.config.variant) + ",\n";
  js += "\"back_link\":" + js_string(back_link) + ",\n";
  const RunFolder run(dir);
  js += "\"summary\":" + json_file_literal(run.summary()) + ",\n";
  js += "\"config\":" + json_file_literal(run.config()) + ",\n";
  js += "\"progress\":" + progress_literal(run.progress()) + ",\n";
  js += "\"projection\":{\"method\":" + js_string(projection.method) +
        ",\"x_label\":" + js_string(projection.x_label) +
        ",\"y_label\":" + js_string(projection.y_label) +
        ",\"descriptor_dimension\":" + std::to_string(a.descriptors.cols()) + "},\n";
  js += "\"elites\":{\"count\":" + std::to_string(n) + ",\n";
  js += "\"x\":" + js_numbers(x) + ",\n\"y\":" + js_numbers(y) + ",\n";
  js += "\"task_score\":" + js_numbers(record.elite_scores) + ",\n";
  js += "\"fitness\":" + js_numbers(fitness) + ",\n";
  js += "\"in_buffer\":" + js_numbers(buffer) + ",\n\"id\":" + js_numbers(ids) + "},\n";
  js += "\"videos\":" + videos + ",\n\"video_note\":" + js_string(video_note) + "\n};\n";

  std::string details = "// written by ruda explore\nwindow.RUDA_DETAILS = {\n";
  details += "\"final_pose\":" + js_numbers(feature_block(a, kFeatureFinalPose, 6)) + ",\n";
  details += "\"up_z\":" + js_numbers(feature_block(a, kFeatureUpZ, 1)) + ",\n";
  details += "\"duty_factor\":" + js_numbers(feature_block(a, kFeatureDutyFactor, 6)) + ",\n";
  details +=
      "\"body_orientation\":" + js_numbers(feature_block(a, kFeatureBodyOrientation, 6)) + "\n};\n";
  return {js, details};
}

RunPageReport write_run_page(const std::string& run_dir, const std::string& out_dir,
                             const RunPageOptions& o) {
  // checked input: a finished run (read_run_record names what is missing)
  const RunRecord record = read_run_record(run_dir);
  RunPageReport report;
  report.elites = record.archive.elites.size();
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw std::runtime_error("cannot write to " + out_dir);

  // the videos first: the slow part, and the one that can fail
  std::vector<std::size_t> rows =
      run_page_video_rows(record.archive, record.elite_scores, o.videos);
  std::string why;
  if (o.videos <= 0) {
    report.video_note =
        "no videos rendered (--videos 0): ruda explore --videos K renders the K best";
  } else if (!render_available(&why)) {
    report.video_note = why;
    rows.clear();
  } else if (!rows.empty()) {
    EliteSelection selection;
    selection.kind = EliteSelection::Kind::kIndex;
    selection.rows = rows;
    RunConfig config;
    const std::vector<RenderItem> items = render_items_from_run(run_dir, selection, 0, &config);
    RenderSettings settings = o.render;
    settings.engine = config.engine;
    settings.dart = config.dart_options();
    const RenderOutputs planned = plan_render_outputs((out / "videos").string(), items, false,
                                                      /*overwrite=*/true);
    ModelPtr model = load_model(config.model);
    report.videos = render_elites(model.get(), items, settings, planned, o.progress).videos;
  }

  // the data, the assets, and the page last: a page never names files not yet written
  const RunPageData data = run_page_data(record, rows, report.video_note, o.back_link);
  write_page_file(out, "data.js", data.data_js);
  write_page_file(out, "elite_details.js", data.details_js);
  write_page_file(out, "explorer.css", kExplorerCss);
  write_page_file(out, "charts.js", kExplorerChartsJs);
  write_page_file(out, "run.js", kExplorerRunJs);
  write_page_file(out, "index.html", kExplorerRunHtml);
  report.page = (out / "index.html").string();
  return report;
}

}  // namespace ruda
