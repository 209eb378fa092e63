#include "leggo/experiment/hdf5_log.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cstring>

namespace leggo::experiment {
namespace {

constexpr std::size_t kBatchRows = 4096;  // five seconds of ticks; also the chunk length
constexpr unsigned kDeflateLevel = 4;     // most of the gain of 9 at a fraction of its time (numeric logs)
constexpr int kDecimals = 6;              // as log.csv prints them (run_log.cpp)

bool setStringAttribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);  // units such as N·m and m/s²
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, value.empty() ? "" : value.c_str()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

bool setColumnList(hid_t file, const std::vector<LogColumn>& columns) {
  std::vector<const char*> names;
  for (const LogColumn& c : columns) names.push_back(c.name.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t n = names.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(file, "columns", type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, names.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

// Once per process, before any other HDF5 call. HDF5 1.10 frees a file
// whose closing flush fails (a full disk) but keeps its id registered; the
// exit handler it installs by default then closes that id again and
// crashes (SIGSEGV after "nothing was published"). Every file this writer
// opens is closed by close(), on every path out of a run, so the handler
// has nothing to do and is not installed.
void initHdf5() {
  static const bool done = [] {
    H5dont_atexit();
    H5open();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes, not printed
    return true;
  }();
  (void)done;
}

}  // namespace

Hdf5LogWriter::Hdf5LogWriter(const std::string& path) : path_(path) {
  initHdf5();
  file_ = H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) {
    fail("cannot create the file");
    return;
  }
  const std::vector<LogColumn> columns = logColumns();
  if (!setColumnList(file_, columns)) fail("cannot write the column list");
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kBatchRows;
  for (const LogColumn& c : columns) {
    const hid_t space = H5Screate_simple(1, &zero, &unlimited);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 1, &chunk);
    // Kept to log.csv's six decimals (HDF5's scale-offset filter: values as
    // integer micro-units, packed in as few bits as the chunk's range needs),
    // then deflated: the same information as the CSV at a fraction of it.
    H5Pset_scaleoffset(props, H5Z_SO_FLOAT_DSCALE, kDecimals);
    H5Pset_deflate(props, kDeflateLevel);
    const hid_t d = H5Dcreate2(file_, c.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Pclose(props);
    H5Sclose(space);
    if (d < 0 || !setStringAttribute(d, "unit", c.unit) || !setStringAttribute(d, "meaning", c.meaning)) {
      fail("cannot create the dataset " + c.name);
      if (d >= 0) H5Dclose(d);
      return;
    }
    datasets_.push_back(d);
  }
  columns_.assign(datasets_.size(), {});
  for (auto& c : columns_) c.reserve(kBatchRows);
}

Hdf5LogWriter::~Hdf5LogWriter() { close(); }

// With the system's reason where HDF5's file driver left one (errno is
// cleared before each batch and before closing, so it is this failure's).
void Hdf5LogWriter::fail(const std::string& what) {
  if (failed_) return;
  failed_ = true;
  const int e = errno;
  error_ = what + (e != 0 ? std::string(": ") + std::strerror(e) : std::string()) + " (" + path_ + ")";
}

void Hdf5LogWriter::write(const RunRow& row) {
  if (failed_ || file_ < 0) return;
  rowValues(row, values_);
  for (std::size_t k = 0; k < columns_.size() && k < values_.size(); ++k) columns_[k].push_back(values_[k]);
  if (columns_.front().size() >= kBatchRows) flush();
}

bool Hdf5LogWriter::flush() {
  if (failed_ || columns_.empty() || columns_.front().empty()) return !failed_;
  errno = 0;
  const hsize_t n = columns_.front().size();
  const hsize_t start = rows_written_, total = rows_written_ + n;
  for (std::size_t k = 0; k < datasets_.size() && !failed_; ++k) {
    const hid_t d = datasets_[k];
    if (H5Dset_extent(d, &total) < 0) {
      fail("cannot extend a dataset");
      break;
    }
    const hid_t file_space = H5Dget_space(d);
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &start, nullptr, &n, nullptr);
    const hid_t memory = H5Screate_simple(1, &n, nullptr);
    if (H5Dwrite(d, H5T_NATIVE_DOUBLE, memory, file_space, H5P_DEFAULT, columns_[k].data()) < 0) fail("cannot write");
    H5Sclose(memory);
    H5Sclose(file_space);
    columns_[k].clear();
  }
  rows_written_ = total;
  return !failed_;
}

bool Hdf5LogWriter::close() {
  if (file_ < 0) return !failed_;
  flush();
  errno = 0;
  for (const hid_t d : datasets_) H5Dclose(d);
  datasets_.clear();
  if (!failed_ && H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
  if (H5Fclose(file_) < 0) fail("cannot close");
  file_ = -1;
  return !failed_;
}

}  // namespace leggo::experiment
