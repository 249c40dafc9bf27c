#include "tasks/analysis/gnuplot.h"

#include <filesystem>
#include <stdexcept>

#include "engine/util/atomic_file.h"
#include "engine/util/child_process.h"
#include "engine/util/file_read.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

}  // namespace

std::string output_for(const std::string& path) { return process_temporary_for(path); }

std::string gnuplot_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'') {
      q += "''";
    } else if (u < 0x20 || u == 0x7f) {
      // a control character cannot stand in a single-quoted string: close it, join an octal
      // escape (no user text in double quotes), reopen
      const char octal[] = {'\\', static_cast<char>('0' + (u >> 6)),
                            static_cast<char>('0' + ((u >> 3) & 7)),
                            static_cast<char>('0' + (u & 7)), 0};
      q += "'.\"";
      q += octal;
      q += "\".'";
    } else {
      q += c;
    }
  }
  return q + "'";
}

void run_gnuplot(const std::string& script, const std::string& script_path,
                 const std::vector<std::string>& outputs) {
  // the script and gnuplot's log are temporaries too: a process killed here leaves nothing that
  // is not recognised as one (atomic_file.h)
  const std::string script_file = reserve_temporary_for(script_path);
  const std::string log = reserve_temporary_for(script_path + ".log");
  auto clean = [&] {
    remove_quietly(script_file);
    remove_quietly(log);
    for (const auto& o : outputs) remove_quietly(output_for(o));
  };
  int status = 0;
  try {
    write_file_atomically(script_file, script + "\nunset output\n");
    ChildProcess gnuplot({"gnuplot", script_file},
                         {ChildStream::kNull, ChildStream::kLog, ChildStream::kLog, log,
                          "apt-get install gnuplot-nox"});
    status = gnuplot.wait();
  } catch (const std::exception&) {
    clean();
    throw;
  }
  if (status != 0) {
    const std::string last = last_line_of(log);
    clean();
    throw std::runtime_error("gnuplot failed on " + script_path + ": " + last);
  }
  // every output checked before any is renamed: all appear, or none
  for (const auto& o : outputs) {
    if (!fs::exists(output_for(o))) {
      clean();
      throw std::runtime_error("gnuplot did not write " + o);
    }
  }
  for (const auto& o : outputs) fs::rename(output_for(o), o);
  remove_quietly(script_file);
  remove_quietly(log);
}

}  // namespace ruda
