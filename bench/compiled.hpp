// A generated CasADi C function called the way a controller calls it: dlopen, dlsym, the
// work array sizes asked once, work arrays and outputs preallocated, one checkout.
#pragma once

#include <dlfcn.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace casadyn::bench {

// One shared library, open for the life of the object.
class SharedLibrary {
 public:
  explicit SharedLibrary(const std::string& path)
      : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) throw std::runtime_error("dlopen " + path + ": " + dlerror());
  }
  ~SharedLibrary() {
    if (handle_) dlclose(handle_);
  }
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  void* symbol(const std::string& name, bool required = true) const {
    void* s = dlsym(handle_, name.c_str());
    if (!s && required) throw std::runtime_error("dlsym " + name + ": not in the library");
    return s;
  }

 private:
  void* handle_;
};

// CasADi's C API of one generated function (casadi_int is long long in casadyn's builds).
class CompiledFunction {
 public:
  using Int = long long;
  CompiledFunction(const SharedLibrary& lib, const std::string& symbol) : symbol_(symbol) {
    eval_ = reinterpret_cast<Eval>(lib.symbol(symbol));
    auto work = reinterpret_cast<int (*)(Int*, Int*, Int*, Int*)>(lib.symbol(symbol + "_work"));
    auto n_in = reinterpret_cast<Int (*)()>(lib.symbol(symbol + "_n_in"));
    auto n_out = reinterpret_cast<Int (*)()>(lib.symbol(symbol + "_n_out"));
    auto sp_in = reinterpret_cast<const Int* (*)(Int)>(lib.symbol(symbol + "_sparsity_in"));
    auto sp_out = reinterpret_cast<const Int* (*)(Int)>(lib.symbol(symbol + "_sparsity_out"));
    incref_ = reinterpret_cast<void (*)()>(lib.symbol(symbol + "_incref", false));
    decref_ = reinterpret_cast<void (*)()>(lib.symbol(symbol + "_decref", false));
    checkout_ = reinterpret_cast<int (*)()>(lib.symbol(symbol + "_checkout", false));
    release_ = reinterpret_cast<void (*)(int)>(lib.symbol(symbol + "_release", false));
    Int sz_arg = 0, sz_res = 0, sz_iw = 0, sz_w = 0;
    if (work(&sz_arg, &sz_res, &sz_iw, &sz_w)) throw std::runtime_error(symbol + "_work failed");
    for (Int i = 0; i < n_in(); ++i) nnz_in_.push_back(nnz(sp_in(i)));
    for (Int i = 0; i < n_out(); ++i) {
      sparsity_out_.push_back(sp_out(i));
      nnz_out_.push_back(nnz(sp_out(i)));
    }
    arg_.assign(static_cast<std::size_t>(std::max<Int>(sz_arg, n_in())), nullptr);
    res_.assign(static_cast<std::size_t>(std::max<Int>(sz_res, n_out())), nullptr);
    iw_.assign(static_cast<std::size_t>(sz_iw) + 1, 0);
    w_.assign(static_cast<std::size_t>(sz_w) + 1, 0.0);
    for (std::size_t i = 0; i < nnz_out_.size(); ++i) out_.emplace_back(nnz_out_[i] + 1, 0.0);
    for (std::size_t i = 0; i < out_.size(); ++i) res_[i] = out_[i].data();
    if (incref_) incref_();
    mem_ = checkout_ ? checkout_() : 0;
  }
  ~CompiledFunction() {
    if (release_) release_(mem_);
    if (decref_) decref_();
  }
  CompiledFunction(const CompiledFunction&) = delete;
  CompiledFunction& operator=(const CompiledFunction&) = delete;

  const std::vector<Int>& nnz_in() const { return nnz_in_; }
  // Evaluates with inputs[i] pointing at nnz_in()[i] values; returns the first output entry.
  double operator()(const double* const* inputs) {
    for (std::size_t i = 0; i < nnz_in_.size(); ++i) arg_[i] = inputs[i];
    if (eval_(arg_.data(), res_.data(), iw_.data(), w_.data(), mem_))
      throw std::runtime_error(symbol_ + " returned an error");
    return out_[0][0];
  }
  const std::vector<double>& output(int i) const { return out_[i]; }
  // Output i with its structural zeros filled in: nrow x ncol, column-major (for a check
  // against a dense reference).
  std::vector<double> dense_output(int i) const {
    const Int* sp = sparsity_out_[i];
    const Int nrow = sp[0], ncol = sp[1];
    std::vector<double> dense(static_cast<std::size_t>(nrow * ncol), 0.0);
    if (sp[2] == 1) {
      std::copy(out_[i].begin(), out_[i].begin() + nrow * ncol, dense.begin());
      return dense;
    }
    const Int *colind = sp + 2, *row = sp + 3 + ncol;
    for (Int c = 0; c < ncol; ++c)
      for (Int k = colind[c]; k < colind[c + 1]; ++k) dense[row[k] + c * nrow] = out_[i][k];
    return dense;
  }

 private:
  using Eval = int (*)(const double**, double**, Int*, double*, int);
  // CasADi's compact sparsity: {nrow, ncol, 1} for dense, else {nrow, ncol, 0, colind..., row...}.
  static Int nnz(const Int* sp) {
    const Int nrow = sp[0], ncol = sp[1];
    if (sp[2] == 1) return nrow * ncol;  // a sparse pattern's colind[0] is 0
    return sp[2 + ncol];
  }
  std::string symbol_;
  Eval eval_ = nullptr;
  void (*incref_)() = nullptr;
  void (*decref_)() = nullptr;
  int (*checkout_)() = nullptr;
  void (*release_)(int) = nullptr;
  int mem_ = 0;
  std::vector<Int> nnz_in_, nnz_out_;
  std::vector<const Int*> sparsity_out_;  // the library's static compact patterns
  std::vector<const double*> arg_;
  std::vector<double*> res_;
  std::vector<Int> iw_;
  std::vector<double> w_;
  std::vector<std::vector<double>> out_;
};

}  // namespace casadyn::bench
