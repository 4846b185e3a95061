// One clear message for bad input: the file, the entry, what to do.
#pragma once

#include <stdexcept>
#include <string>

namespace floe::simulation
{
  class InputError : public std::runtime_error
  {
  public:
    InputError(const std::string &file, const std::string &entry,
               const std::string &message)
      : std::runtime_error(file + ": " + (entry.empty() ? "" : "entry '" + entry + "': ") + message)
      , file_(file)
      , entry_(entry)
    {}
    const std::string &file() const { return file_; }
    const std::string &entry() const { return entry_; }

  private:
    std::string file_, entry_;
  };
} // namespace floe::simulation
