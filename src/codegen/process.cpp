#include "process.hpp"

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "casadyn/codegen/codegen.hpp"

namespace casadyn::codegen {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CodegenError("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run_command(const std::string& command, const fs::path& log, std::string* output) {
  const int status = std::system((command + " >" + shell_quote(log.string()) + " 2>&1").c_str());
  if (output) {
    std::error_code ec;
    *output = fs::exists(log, ec) ? read_file(log) : std::string();
  }
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace casadyn::codegen

namespace casadyn {

// "cc", not clang where installed (DESIGN.md's default): GCC at its levels compiles the large
// functions faster than clang at -O2 and its code runs fewer instructions on the small ones
// (docs/benchmarks/compilers.md). `--cc clang` chooses it.
std::string default_c_compiler() { return "cc"; }

}  // namespace casadyn

namespace casadyn::codegen {

std::string compiler_version(const std::string& compiler, const fs::path& scratch) {
  std::string out;
  if (run_command(compiler + " --version", scratch / "cc-version.log", &out) != 0)
    throw CodegenError("the C compiler '" + compiler + "' does not run: " + out);
  return out.substr(0, out.find('\n'));
}

fs::path temporary_beside(const fs::path& dir, const std::string& name) {
  return dir / ("." + name + ".tmp-" + std::to_string(::getpid()));
}

void write_atomically(const fs::path& dir, const std::string& name, const std::string& bytes) {
  const fs::path tmp = temporary_beside(dir, name);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw CodegenError("cannot write " + tmp.string());
  }
  fs::rename(tmp, dir / name);
}

void copy_atomically(const fs::path& from, const fs::path& dir, const std::string& name) {
  const fs::path tmp = temporary_beside(dir, name);
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
  fs::rename(tmp, dir / name);
}

ScratchDir::ScratchDir() {
  std::string templ = (fs::temp_directory_path() / "casadyn-generate-XXXXXX").string();
  if (!::mkdtemp(templ.data())) throw CodegenError("cannot create a temporary directory");
  path = templ;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

CompilePool::CompilePool(int threads) {
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

void CompilePool::add(std::string what, std::string command, fs::path log) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back({std::move(what), std::move(command), std::move(log)});
  }
  cv_.notify_one();
}

std::vector<std::string> CompilePool::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
  return failures_;
}

void CompilePool::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return done_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    std::string output;
    if (run_command(job.command, job.log, &output) != 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      failures_.push_back(job.what + ": " + job.command + "\n" + output);
    }
  }
}

}  // namespace casadyn::codegen
