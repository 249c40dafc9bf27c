// What every fuzz target shares: a reader given arbitrary bytes must return or throw one of the
// errors it documents (std::runtime_error, std::invalid_argument, each with a message); anything
// else escaping (a crash, a sanitizer report, std::bad_alloc, a JSON library exception, a
// std::length_error) is a finding. Built as a libFuzzer binary in tools/test.sh's fuzz stage and,
// with replay_main.cc, as a plain program that replays the corpus in every other build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ruda::fuzz {

// runs read(text); a documented error must carry a message, as the CLI prints it
template <typename Read>
void expect_clean(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
}

}  // namespace ruda::fuzz
