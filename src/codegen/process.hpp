// Running the C compiler and writing files for codegen: shell commands, atomic writes, a
// private scratch directory and a pool of compiler processes.
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace casadyn::codegen {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path);  // throws CodegenError
std::string shell_quote(const std::string& s);

// Runs a shell command with its stdout and stderr into `log`; returns its exit status and (in
// `output`) what it wrote.
int run_command(const std::string& command, const fs::path& log, std::string* output);

// The first line of `<compiler> --version` (part of the cache key); throws CodegenError where
// the compiler does not run.
std::string compiler_version(const std::string& compiler, const fs::path& scratch);

// Writes `bytes` to dir/name (or copies `from` there) through a temporary file in dir and a
// rename, so that a killed run never leaves a half-written file under the final name.
// The temporary file beside dir/name that an atomic write goes through.
fs::path temporary_beside(const fs::path& dir, const std::string& name);
void write_atomically(const fs::path& dir, const std::string& name, const std::string& bytes);
void copy_atomically(const fs::path& from, const fs::path& dir, const std::string& name);

// A private scratch directory under the system's temporary directory, removed on exit.
struct ScratchDir {
  fs::path path;
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};

// Compiler processes run by a few threads while the main thread goes on building functions.
class CompilePool {
 public:
  explicit CompilePool(int threads);
  ~CompilePool() { finish(); }
  CompilePool(const CompilePool&) = delete;
  CompilePool& operator=(const CompilePool&) = delete;

  void add(std::string what, std::string command, fs::path log);
  // Waits for every job; returns the failures ("what: command\ncompiler output").
  std::vector<std::string> finish();

 private:
  struct Job {
    std::string what, command;
    fs::path log;
  };
  void work();

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  bool done_ = false;
  std::vector<std::string> failures_;
  std::vector<std::thread> workers_;
};

}  // namespace casadyn::codegen
