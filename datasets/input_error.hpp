#pragma once
// The error every loader throws on bad input: it names the file, the line and the problem.
#include <stdexcept>
#include <string>

namespace pdr::datasets {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, std::string problem)
      : std::runtime_error(format(file, line, problem)),
        file_(std::move(file)),
        line_(line),
        problem_(std::move(problem)) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  ///< 1-based; 0 when the problem is the whole file
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& f, std::size_t line, const std::string& p) {
    return line > 0 ? f + ":" + std::to_string(line) + ": " + p : f + ": " + p;
  }
  std::string file_;
  std::size_t line_;
  std::string problem_;
};

}  // namespace pdr::datasets
