// Batches of samples through one function of a generated library (GeneratedFunctions.
// evaluate_batch): the library's own C API (CasADi's generated `<f>`, `<f>_work`,
// `<f>_sparsity_in`, ...), a loop over the samples in C++, in `threads` threads, each with its
// own work buffers and checked-out memory. Touches no Python object: the caller releases the GIL
// around run().
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace casadyn::python {

// n samples of a rows x cols matrix, each sample's block row-major (numpy C order), blocks one
// after another.
struct BatchArray {
  double* data;
  long n, rows, cols;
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
  // std::invalid_argument unless the inputs match inputs() and have one sample count.
  void check(const std::vector<BatchArray>& inputs) const;
  // outputs: preallocated and zeroed, outputs()' shapes, the inputs' sample count. Throws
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
