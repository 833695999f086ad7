#include "batch.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "ranges.hpp"

namespace casadyn::python {

namespace {

// CasADi's C API of a generated function (casadi_int is long long in casadyn's libraries).
using Int = long long;
struct Api {
  int (*eval)(const double**, double**, Int*, double*, int) = nullptr;
  int (*work)(Int*, Int*, Int*, Int*) = nullptr;
  const Int* (*sparsity_in)(Int) = nullptr;
  const Int* (*sparsity_out)(Int) = nullptr;
  Int (*n_in)(void) = nullptr;
  Int (*n_out)(void) = nullptr;
  int (*checkout)(void) = nullptr;
  void (*release)(int) = nullptr;
  void (*incref)(void) = nullptr;
  void (*decref)(void) = nullptr;
};

// dlopen'ed for one call (the generated library's own reference count keeps its memory).
class Library {
 public:
  explicit Library(const std::string& path) : handle_(::dlopen(path.c_str(), RTLD_NOW)) {
    if (!handle_) throw std::invalid_argument("cannot load " + path + ": " + ::dlerror());
  }
  ~Library() { ::dlclose(handle_); }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  template <class F>
  void get(F& f, const std::string& name, bool required = true) const {
    f = reinterpret_cast<F>(::dlsym(handle_, name.c_str()));
    if (!f && required) throw std::invalid_argument("the library has no symbol " + name);
  }

 private:
  void* handle_;
};

// A CCS pattern. CasADi's generated code stores it compressed: nrow, ncol, colind[ncol + 1],
// row[nnz]; or, for a dense one, nrow, ncol, 1 (colind[0] of a CCS pattern is 0, so a 1 marks
// the dense form).
struct Pattern {
  Int rows = 0, cols = 0;
  std::vector<Int> colind, row;
  Int nnz() const { return colind[std::size_t(cols)]; }
  // a dense row or column: its nonzeros are a sample's block as numpy stores it (no copy)
  bool direct() const { return nnz() == rows * cols && (rows == 1 || cols == 1); }
};

Pattern pattern(const Int* sp) {
  Pattern p{sp[0], sp[1], {}, {}};
  if (sp[2] == 1) {  // dense
    for (Int c = 0; c <= p.cols; ++c) p.colind.push_back(c * p.rows);
    for (Int c = 0; c < p.cols; ++c)
      for (Int r = 0; r < p.rows; ++r) p.row.push_back(r);
  } else {
    p.colind.assign(sp + 2, sp + 3 + p.cols);
    p.row.assign(sp + 3 + p.cols, sp + 3 + p.cols + p.colind.back());
  }
  return p;
}

}  // namespace

struct BatchFunction::Impl {
  Library library;
  Api api;
  std::vector<Pattern> in, out;
  Int sz_arg = 0, sz_res = 0, sz_iw = 0, sz_w = 0;
  explicit Impl(const std::string& path) : library(path) {}
};

BatchFunction::BatchFunction(const std::string& library, const std::string& symbol)
    : impl_(std::make_unique<Impl>(library)), symbol_(symbol) {
  const Library& lib = impl_->library;
  Api& api = impl_->api;
  lib.get(api.eval, symbol);
  lib.get(api.work, symbol + "_work");
  lib.get(api.sparsity_in, symbol + "_sparsity_in");
  lib.get(api.sparsity_out, symbol + "_sparsity_out");
  lib.get(api.n_in, symbol + "_n_in");
  lib.get(api.n_out, symbol + "_n_out");
  lib.get(api.checkout, symbol + "_checkout", false);
  lib.get(api.release, symbol + "_release", false);
  lib.get(api.incref, symbol + "_incref", false);
  lib.get(api.decref, symbol + "_decref", false);
  for (Int i = 0; i < api.n_in(); ++i) {
    impl_->in.push_back(pattern(api.sparsity_in(i)));
    inputs_.push_back({long(impl_->in.back().rows), long(impl_->in.back().cols)});
  }
  for (Int o = 0; o < api.n_out(); ++o) {
    impl_->out.push_back(pattern(api.sparsity_out(o)));
    outputs_.push_back({long(impl_->out.back().rows), long(impl_->out.back().cols)});
  }
  if (api.work(&impl_->sz_arg, &impl_->sz_res, &impl_->sz_iw, &impl_->sz_w) != 0)
    throw std::runtime_error(symbol + "_work failed");
  if (api.incref) api.incref();
}

BatchFunction::~BatchFunction() {
  if (impl_->api.decref) impl_->api.decref();
}

bool BatchFunction::dense_output(std::size_t o) const {
  const Pattern& p = impl_->out.at(o);
  return p.nnz() == p.rows * p.cols;
}

void BatchFunction::check(const std::vector<BatchArray>& inputs) const {
  if (inputs.size() != inputs_.size())
    throw std::invalid_argument(symbol_ + " takes " + std::to_string(inputs_.size()) +
                                " inputs, not " + std::to_string(inputs.size()));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const BatchArray& a = inputs[i];
    if (a.rows != inputs_[i].first || a.cols != inputs_[i].second)
      throw std::invalid_argument("input " + std::to_string(i) + " of " + symbol_ + " is " +
                                  std::to_string(inputs_[i].first) + " x " +
                                  std::to_string(inputs_[i].second) + " per sample, not " +
                                  std::to_string(a.rows) + " x " + std::to_string(a.cols));
    if (a.n != inputs[0].n)
      throw std::invalid_argument("every input needs the same number of samples: " +
                                  std::to_string(a.n) + " against " + std::to_string(inputs[0].n));
  }
}

void BatchFunction::run(const std::vector<BatchArray>& inputs,
                        const std::vector<BatchArray>& outputs, int threads) const {
  const Impl& f = *impl_;
  const Api& api = f.api;
  const Int n_in = Int(f.in.size()), n_out = Int(f.out.size());
  const long n = outputs.empty() ? 0 : outputs[0].n;
  const int workers = int(std::max<long>(1, std::min<long>(threads, n)));
  // each worker's memory checked out in this thread (the generated checkout is not thread-safe)
  std::vector<int> memory;
  for (int t = 0; t < workers; ++t) memory.push_back(api.checkout ? api.checkout() : 0);
  std::vector<char> in_place;
  for (std::size_t o = 0; o < f.out.size(); ++o)
    in_place.push_back(f.out[o].direct() || (outputs[o].column_major && dense_output(o)));
  auto work = [&](long t, long begin, long end) {
    std::vector<const double*> arg(std::size_t(std::max<Int>(f.sz_arg, n_in)), nullptr);
    std::vector<double*> res(std::size_t(std::max<Int>(f.sz_res, n_out)), nullptr);
    std::vector<Int> iw(std::size_t(f.sz_iw));
    std::vector<double> w(std::size_t(f.sz_w));
    std::vector<std::vector<double>> in_nz, out_nz;
    for (const Pattern& p : f.in) in_nz.emplace_back(std::size_t(p.nnz()));
    for (const Pattern& p : f.out) out_nz.emplace_back(std::size_t(p.nnz()));
    for (Int i = 0; i < n_in; ++i) arg[std::size_t(i)] = in_nz[std::size_t(i)].data();
    for (Int o = 0; o < n_out; ++o) res[std::size_t(o)] = out_nz[std::size_t(o)].data();
    for (long s = begin; s < end; ++s) {
      // a sample's (rows, cols) block is row-major (numpy's C order); CasADi's nonzeros CCS
      for (Int i = 0; i < n_in; ++i) {
        const Pattern& p = f.in[std::size_t(i)];
        const double* x =
            inputs[std::size_t(i)].data + std::size_t(s) * std::size_t(p.rows * p.cols);
        if (p.direct()) {
          arg[std::size_t(i)] = x;
          continue;
        }
        for (Int c = 0; c < p.cols; ++c)
          for (Int k = p.colind[std::size_t(c)]; k < p.colind[std::size_t(c + 1)]; ++k)
            in_nz[std::size_t(i)][std::size_t(k)] = x[p.row[std::size_t(k)] * p.cols + c];
      }
      // a dense output in CasADi's order (a vector, or a column-major block) is written in
      // place; the others through the nonzeros, their structural zeros set to 0
      for (Int o = 0; o < n_out; ++o) {
        const Pattern& p = f.out[std::size_t(o)];
        if (in_place[std::size_t(o)])
          res[std::size_t(o)] =
              outputs[std::size_t(o)].data + std::size_t(s) * std::size_t(p.rows * p.cols);
      }
      if (api.eval(arg.data(), res.data(), iw.data(), w.data(), memory[std::size_t(t)]) != 0)
        throw std::runtime_error(symbol_ + " failed on sample " + std::to_string(s));
      for (Int o = 0; o < n_out; ++o) {
        if (in_place[std::size_t(o)]) continue;
        const Pattern& p = f.out[std::size_t(o)];
        double* y = outputs[std::size_t(o)].data + std::size_t(s) * std::size_t(p.rows * p.cols);
        if (p.nnz() < p.rows * p.cols) std::fill(y, y + p.rows * p.cols, 0.0);
        // entry (r, c) at r cols + c (row-major) or r + c rows (column-major)
        const Int row_step = outputs[std::size_t(o)].column_major ? 1 : p.cols;
        const Int col_step = outputs[std::size_t(o)].column_major ? p.rows : 1;
        for (Int c = 0; c < p.cols; ++c)
          for (Int k = p.colind[std::size_t(c)]; k < p.colind[std::size_t(c + 1)]; ++k)
            y[p.row[std::size_t(k)] * row_step + c * col_step] =
                out_nz[std::size_t(o)][std::size_t(k)];
      }
    }
  };
  const std::exception_ptr error = run_ranges(n, workers, work);
  for (int m : memory)
    if (api.release) api.release(m);
  if (error) std::rethrow_exception(error);
}

}  // namespace casadyn::python
