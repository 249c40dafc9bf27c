#include "tasks/explore/sweep_page.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/util/atomic_file.h"
#include "engine/util/csv_table.h"
#include "engine/util/file_read.h"
#include "tasks/explore/js_literal.h"
#include "tasks/explore/page_assets.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// the sorted names of the entries of dir that pass `keep`
template <typename Keep>
std::vector<std::string> sorted_entries(const fs::path& dir, Keep keep) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (keep(entry)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// a CSV file as {"columns":[...],"rows":[[...],...]}, cells as written (null when missing)
std::string csv_literal(const fs::path& path) {
  if (!fs::exists(path)) return "null";
  const CsvTable t = read_csv(path.string());
  std::string rows = "[";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r) rows += ',';
    rows += js_strings(t.rows[r]);
  }
  return "{\"columns\":" + js_strings(t.columns) + ",\"rows\":" + rows + "]}";
}

// the per-group curves: curves-TASK-VARIANT.csv, every numeric column by name
std::string curves_literal(const fs::path& data_dir) {
  const auto files = sorted_entries(data_dir, [](const fs::directory_entry& e) {
    const std::string n = e.path().filename().string();
    return n.rfind("curves-", 0) == 0 && e.path().extension() == ".csv";
  });
  std::string out = "[";
  bool first = true;
  for (const auto& file : files) {
    // the group from the name: a task's name has no '-', a variant's neither
    const std::string stem = fs::path(file).stem().string().substr(7);
    const auto dash = stem.find('-');
    if (dash == std::string::npos) continue;
    const std::string task = stem.substr(0, dash), variant = stem.substr(dash + 1);
    const CsvTable t = read_csv((data_dir / file).string());
    std::string columns = "{";
    bool first_column = true;
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      if (!t.is_numeric(i)) continue;
      if (!first_column) columns += ',';
      first_column = false;
      columns += js_string(t.columns[i]) + ":" + js_numbers(t.numbers(i));
    }
    if (!first) out += ",\n";
    first = false;
    out += "{\"task\":" + js_string(task) + ",\"variant\":" + js_string(variant) +
           ",\"columns\":" + columns + "}}";
  }
  return out + "]";
}

// claims.json's claims: what the page's table shows of each
std::string claims_literal(const fs::path& path) {
  const auto text = read_file_if_readable(path.string());
  if (!text) return "null";
  const auto claims = nlohmann::json::parse(*text, nullptr, false);
  if (!claims.is_array()) throw std::runtime_error(path.string() + " is not a list of claims");
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : claims) {
    nlohmann::json row;
    for (const char* key : {"id", "text", "section", "status", "p", "p_adjusted", "threshold",
                            "threshold_reported", "pairs_as_claimed", "seeds_needed", "complete"}) {
      if (c.contains(key)) row[key] = c[key];
    }
    row["pairs"] = c.contains("pairs") && c["pairs"].is_array() ? c["pairs"].size() : 0;
    out.push_back(row);
  }
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// a file's text as a string literal (null when missing)
std::string text_literal(const fs::path& path) {
  const auto text = read_file_if_readable(path.string());
  return text ? js_string(*text) : "null";
}

// a run's row of the sweep page: its group and final scores, from its own files (JSON)
std::string run_row(const fs::path& run, const std::string& name, const std::string& page,
                    const std::string& why) {
  nlohmann::json config = nlohmann::json::object(), summary = nlohmann::json::object();
  if (auto t = read_file_if_readable(RunFolder(run).config().string()))
    config = nlohmann::json::parse(*t, nullptr, false);
  if (auto t = read_file_if_readable(RunFolder(run).summary().string()))
    summary = nlohmann::json::parse(*t, nullptr, false);
  auto text = [](const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) ? j[key].dump() : std::string("null");
  };
  return "{\"name\":" + js_string(name) + ",\"task\":" + text(config, "task") +
         ",\"variant\":" + text(config, "variant") + ",\"seed\":" + text(config, "seed") +
         ",\"task_score\":" + text(summary, "task_score") +
         ",\"container_score\":" + text(summary, "container_score") +
         ",\"archive_size\":" + text(summary, "archive_size") + ",\"page\":" + js_string(page) +
         ",\"note\":" + js_string(why) + "}";
}

// every run folder's page (the finished ones) into out/runs, and their rows as a JS array
std::string write_run_pages(const fs::path& sweep, const fs::path& out,
                            const RunPageOptions& run_options, SweepPageReport& report) {
  const auto runs = sorted_entries(sweep / "runs", [](const fs::directory_entry& e) {
    return e.is_directory() && RunFolder(e.path()).is_run();
  });
  RunPageOptions options = run_options;
  options.back_link = "../../index.html";
  std::string rows = "[";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const fs::path run = sweep / "runs" / runs[k];
    std::string page, why;
    if (!RunFolder(run).finished()) {
      why = std::string("unfinished (no ") + RunFolder::kSummary + ")";
    } else if (!fs::exists(RunFolder(run).archive_index())) {
      why = "no archive";
    } else {
      RunPageReport r = write_run_page(run.string(), (out / "runs" / runs[k]).string(), options);
      page = "runs/" + runs[k] + "/index.html";
      report.runs.push_back(std::move(r));
    }
    if (!why.empty()) report.skipped.push_back(runs[k] + ": " + why);
    if (k) rows += ",\n";
    rows += run_row(run, runs[k], page, why);
  }
  return rows + "]";
}

}  // namespace

bool is_sweep_folder(const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  return fs::is_directory(d / "runs", ec) && !RunFolder(d).is_run();
}

SweepPageReport write_sweep_page(const std::string& sweep_dir, const std::string& out_dir,
                                 const RunPageOptions& run_options) {
  const fs::path sweep(sweep_dir), out(out_dir), analysis = sweep / "analysis";
  if (!is_sweep_folder(sweep_dir)) {
    throw std::runtime_error(sweep_dir + " is neither a run folder (" + RunFolder::kConfig +
                             ") nor a sweep " + "folder (runs/)");
  }
  SweepPageReport report;
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw std::runtime_error("cannot write to " + out_dir);
  const std::string run_rows = write_run_pages(sweep, out, run_options, report);

  // the analysis's figures beside the page, where report.md's links point
  report.has_analysis = fs::exists(analysis / "report.md");
  const auto figures = sorted_entries(analysis / "figures", [](const fs::directory_entry& e) {
    return e.path().extension() == ".png";
  });
  if (!figures.empty()) fs::create_directories(out / "figures", ec);
  for (const auto& f : figures) {
    write_file_atomically((out / "figures" / f).string(),
                          read_file((analysis / "figures" / f).string()));
  }
  report.has_claims = fs::exists(sweep / "claims.json");

  // no folder name in the comment: a line break in it would end the comment
  std::string js = "// written by ruda explore\nwindow.RUDA_DATA = {\n";
  js += "\"kind\":\"sweep\",\n\"name\":" +
        js_string(sweep.lexically_normal().filename().empty()
                      ? sweep.lexically_normal().parent_path().filename().string()
                      : sweep.lexically_normal().filename().string()) +
        ",\n";
  js += "\"sweep_dir\":" + js_string(sweep_dir) + ",\n";
  js += "\"report_md\":" + text_literal(analysis / "report.md") + ",\n";
  js += "\"final\":" + csv_literal(analysis / "final.csv") + ",\n";
  js += "\"stats\":" + csv_literal(analysis / "stats.csv") + ",\n";
  js += "\"figures\":" + js_strings(figures) + ",\n";
  js += "\"curves\":" + curves_literal(analysis / "data") + ",\n";
  js += "\"claims\":" + claims_literal(sweep / "claims.json") + ",\n";
  js += "\"runs\":" + run_rows + "\n};\n";
  write_file_atomically((out / "data.js").string(), js);
  write_file_atomically((out / "explorer.css").string(), kExplorerCss);
  write_file_atomically((out / "charts.js").string(), kExplorerChartsJs);
  write_file_atomically((out / "sweep.js").string(), kExplorerSweepJs);
  write_file_atomically((out / "index.html").string(), kExplorerSweepHtml);
  report.page = (out / "index.html").string();
  return report;
}

}  // namespace ruda
