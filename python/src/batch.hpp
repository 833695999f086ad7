// Batches of samples through one function of a generated library (GeneratedFunctions.
// evaluate_batch): the library's own C API (CasADi's generated `<f>`, `<f>_work`,
// `<f>_sparsity_in`, ...), a loop over the samples in C++, in `threads` threads, each with its
// own work buffers and checked-out memory. Touches no Python object: the caller releases the GIL
// around run().
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace casadyn::python {

// n samples of a rows x cols matrix, blocks one after another, each sample's block row-major
// (numpy's C order) or, where column_major, column-major (CasADi's order: a dense output is
// then written in place, without a copy).
struct BatchArray {
  double* data;
  long n, rows, cols;
  bool column_major = false;
};

class BatchFunction {
 public:
  // Loads `library` (dlopen) and looks up `symbol`'s C API; std::invalid_argument where either
  // is missing.
  BatchFunction(const std::string& library, const std::string& symbol);
  ~BatchFunction();
  BatchFunction(const BatchFunction&) = delete;
  BatchFunction& operator=(const BatchFunction&) = delete;

  // (rows, cols) of each input and output, dense.
  const std::vector<std::pair<long, long>>& inputs() const { return inputs_; }
  const std::vector<std::pair<long, long>>& outputs() const { return outputs_; }
  // Whether output o is dense (every entry a structural nonzero).
  bool dense_output(std::size_t o) const;
  // std::invalid_argument unless the inputs match inputs() and have one sample count.
  void check(const std::vector<BatchArray>& inputs) const;
  // outputs: preallocated (run writes every entry, the structural zeros too), outputs()'
  // shapes, the inputs' sample count; a column_major dense output is written in place. Throws
  // std::runtime_error where the function fails on a sample (after every thread stopped).
  void run(const std::vector<BatchArray>& inputs, const std::vector<BatchArray>& outputs,
           int threads) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string symbol_;
  std::vector<std::pair<long, long>> inputs_, outputs_;
};

}  // namespace casadyn::python
