#pragma once
// The run's log as HDF5 (log.h5): the compact, binary twin of log.csv that
// analysis scripts read directly (h5py, pandas, MATLAB, Julia). One 1-D
// float64 dataset per log.csv column, the same names, each with `unit` and
// `meaning` attributes from the one column table (run_log.hpp); chunked,
// kept to log.csv's six decimals (scale-offset filter) and deflated. The file-level attribute `columns`
// lists the names in log.csv's order. Integers and flags (gait signals,
// contacts, the limiter) are stored as the same numbers, in float64.
//
// Written in batches of rows on the caller's thread (the offline runs are
// not real-time). Errors (a full disk) are kept, not thrown, as the CSV
// writer does: ok() turns false and close() reports it.

#include <cstdint>
#include <string>
#include <vector>

#include "leggo/experiment/run_log.hpp"

namespace leggo::experiment {

class Hdf5LogWriter {
 public:
  explicit Hdf5LogWriter(const std::string& path);
  ~Hdf5LogWriter();
  Hdf5LogWriter(const Hdf5LogWriter&) = delete;
  Hdf5LogWriter& operator=(const Hdf5LogWriter&) = delete;
  bool ok() const { return !failed_; }
  void write(const RunRow& row);
  bool close();  ///< writes what is buffered, flushes and closes; false on any error
  std::string error() const { return error_; }

 private:
  bool flush();
  void fail(const std::string& what);

  std::string path_;
  std::int64_t file_ = -1;  // hid_t (HDF5 1.10: int64_t)
  std::vector<std::int64_t> datasets_;
  std::vector<std::vector<double>> columns_;  // the batch not yet written, per column
  std::vector<double> values_;
  unsigned long long rows_written_ = 0;
  bool failed_ = false;
  std::string error_;
};

}  // namespace leggo::experiment
