#include "datasets/formats/mat_layout.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {

constexpr std::size_t kHeaderBytes = 128;  // "MAT-File Header": 116 text, 8 subsystem, 2 version, 2 endian
constexpr std::uint32_t kMiInt32 = 5, kMiUint32 = 6, kMiMatrix = 14, kMiCompressed = 15, kMiUtf8 = 16;
constexpr std::uint32_t kComplexFlag = 0x0800;  // "Array Flags"
// zlib's largest expansion is about 1032:1; a compressed variable claiming more is damaged.
constexpr std::size_t kMaxInflateRatio = 1100;

// Bytes per value of a MAT data type ("Data Element Format", MAT-file data types); 0: not numeric.
std::size_t type_bytes(std::uint32_t type) {
  switch (type) {
    case 1:
    case 2:
    case 16:
      return 1;  // miINT8, miUINT8, miUTF8
    case 3:
    case 4:
    case 17:
      return 2;  // miINT16, miUINT16, miUTF16
    case 5:
    case 6:
    case 7:
    case 18:
      return 4;  // miINT32, miUINT32, miSINGLE, miUTF32
    case 9:
    case 12:
    case 13:
      return 8;  // miDOUBLE, miINT64, miUINT64
    default:
      return 0;
  }
}

// Array classes with one plain data sub-element per part: char (4) and the numeric classes
// (6..15). Cell, struct, object and sparse arrays are not read by pdrbench: they must only fit.
bool plain_class(std::uint32_t cls) { return cls == 4 || (cls >= 6 && cls <= 15); }

std::size_t round_up8(std::size_t n) { return (n + 7) / 8 * 8; }

class Words {  // 32-bit words of a byte buffer in the file's byte order
 public:
  Words(const std::vector<std::uint8_t>& bytes, bool swap) : b_(bytes), swap_(swap) {}
  std::uint32_t at(std::size_t offset) const {
    std::uint32_t v = 0;
    std::memcpy(&v, b_.data() + offset, sizeof v);
    return swap_ ? __builtin_bswap32(v) : v;
  }
  std::size_t size() const { return b_.size(); }
  const std::uint8_t* data() const { return b_.data(); }
  bool swapped() const { return swap_; }

 private:
  const std::vector<std::uint8_t>& b_;
  bool swap_;
};

struct SubElement {
  std::uint32_t type = 0;
  std::size_t data = 0, nbytes = 0, next = 0;
};

// An miMATRIX element's header (flags, dimensions, name) and the check of its data parts
// against the dimensions. `problem` names the first thing wrong, empty when all is right.
struct Matrix {
  std::optional<std::string> name;
  std::uint32_t cls = 0;
  bool complex = false;
  std::vector<std::int64_t> dims;
  std::size_t values = 0;
  std::string problem;

  std::string shape() const {
    std::string s;
    for (std::size_t d = 0; d < dims.size(); ++d) s += (d ? " x " : "") + std::to_string(dims[d]);
    return s;
  }
};

// Reads the sub-element tag at `at`; data must end by `end`. Small elements pack type and size
// into one word ("Small Data Element Format").
std::optional<SubElement> sub_element(const Words& w, std::size_t at, std::size_t end, const std::string& what,
                                      std::string& problem) {
  if (at + 8 > end) {
    problem = "its " + what + " lies beyond the end of the variable";
    return std::nullopt;
  }
  SubElement s;
  const std::uint32_t tag = w.at(at);
  if (tag >> 16) {
    s.type = tag & 0xffffu;
    s.nbytes = tag >> 16;
    s.data = at + 4;
    s.next = at + 8;
    if (s.nbytes > 4) {
      problem = "its " + what + " is a small element claiming " + std::to_string(s.nbytes) + " bytes (at most 4)";
      return std::nullopt;
    }
    return s;
  }
  s.type = tag;
  s.nbytes = w.at(at + 4);
  s.data = at + 8;
  s.next = s.data + round_up8(s.nbytes);
  if (s.data + s.nbytes > end) {
    problem = "its " + what + " claims " + std::to_string(s.nbytes) + " bytes, beyond the end of the variable";
    return std::nullopt;
  }
  return s;
}

// Parses the miMATRIX element whose data run from `begin` to `end` (the tag excluded).
Matrix parse_matrix(const Words& w, std::size_t begin, std::size_t end) {
  Matrix m;
  const auto flags = sub_element(w, begin, end, "array flags", m.problem);
  if (!flags) return m;
  if (flags->type != kMiUint32 || flags->nbytes != 8) {
    m.problem = "its array flags are not two 32-bit words";
    return m;
  }
  m.cls = w.at(flags->data) & 0xffu;
  m.complex = (w.at(flags->data) & kComplexFlag) != 0;
  const auto dims = sub_element(w, flags->next, end, "dimensions", m.problem);
  if (!dims) return m;
  if (dims->type != kMiInt32 || dims->nbytes < 8 || dims->nbytes % 4 != 0) {
    m.problem = "its dimensions are not two or more 32-bit integers";
    return m;
  }
  double count = 1.0;
  for (std::size_t d = 0; d < dims->nbytes / 4; ++d) {
    const auto v = static_cast<std::int32_t>(w.at(dims->data + 4 * d));
    if (v < 0) {
      m.problem = "it has a negative dimension (" + std::to_string(v) + ")";
      return m;
    }
    m.dims.push_back(v);
    count *= v;
  }
  const auto name = sub_element(w, dims->next, end, "name", m.problem);
  if (!name) return m;
  if (type_bytes(name->type) != 1) {
    m.problem = "its name is not a string of bytes";
    return m;
  }
  m.name = std::string(reinterpret_cast<const char*>(w.data() + name->data), name->nbytes);
  if (!plain_class(m.cls)) return m;
  if (count * 8.0 > static_cast<double>(std::numeric_limits<std::size_t>::max() / 2)) {
    m.problem = "it claims " + m.shape() + " values, more than any file can hold";
    return m;
  }
  m.values = static_cast<std::size_t>(count);
  std::size_t at = name->next;
  for (const char* part : {"data", "imaginary part"}) {
    if (std::string(part) != "data" && !m.complex) break;
    const auto p = sub_element(w, at, end, part, m.problem);
    if (!p) return m;
    const std::size_t bytes = type_bytes(p->type);
    if (bytes == 0) {
      m.problem = std::string("its ") + part + " has element type " + std::to_string(p->type) + ", not a numeric type";
      return m;
    }
    // UTF-8 text takes one or more bytes per character; every other type exactly its size.
    const bool ok = m.cls == 4 && p->type == kMiUtf8 ? p->nbytes >= m.values : p->nbytes == m.values * bytes;
    if (!ok) {
      m.problem = "it is " + m.shape() + " (" + std::to_string(m.values) + " values of " + std::to_string(bytes) +
                  " bytes = " + std::to_string(m.values * bytes) + " bytes) but its " + part + " hold " +
                  std::to_string(p->nbytes) + " bytes";
      return m;
    }
    at = p->next;
  }
  return m;
}

std::string variable_text(const Matrix& m, std::size_t offset) {
  return m.name ? "variable '" + *m.name + "'" : "the variable at byte " + std::to_string(offset);
}

struct Inflated {
  std::vector<std::uint8_t> bytes;
  bool complete = false;  // the zlib stream ended properly
  std::string error;      // zlib's complaint about damaged data
};

Inflated inflate_bytes(const std::uint8_t* in, std::size_t n) {
  Inflated out;
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) {
    out.error = "zlib cannot start";
    return out;
  }
  const std::size_t cap = kMaxInflateRatio * n + 4096;
  zs.next_in = const_cast<Bytef*>(in);
  zs.avail_in = static_cast<uInt>(n);
  std::uint8_t chunk[65536];
  for (;;) {
    zs.next_out = chunk;
    zs.avail_out = sizeof chunk;
    const int ret = inflate(&zs, Z_NO_FLUSH);
    out.bytes.insert(out.bytes.end(), chunk, chunk + (sizeof chunk - zs.avail_out));
    if (ret == Z_STREAM_END) {
      out.complete = true;
      break;
    }
    if (ret == Z_BUF_ERROR && zs.avail_in == 0) break;  // the input ended mid-stream
    if (ret != Z_OK) {
      out.error = zs.msg ? zs.msg : "damaged compressed data";
      break;
    }
    if (out.bytes.size() > cap) {
      out.error = "expands beyond " + std::to_string(kMaxInflateRatio) + " times its size";
      break;
    }
  }
  inflateEnd(&zs);
  return out;
}

// The variable inside a compressed element: one whole miMATRIX element in the zlib stream.
void check_compressed(const std::string& path, const Words& file, std::size_t offset, std::size_t n,
                      MatLayoutVariable& var) {
  const auto fail = [&](const std::string& what, const std::string& problem) {
    throw InputError(path, 0, what + " (compressed, at byte " + std::to_string(offset) + ") is damaged: " + problem);
  };
  const Inflated z = inflate_bytes(file.data() + offset + 8, n);
  const std::string where = "the variable at byte " + std::to_string(offset);
  if (!z.error.empty()) fail(where, "zlib: " + z.error);
  const std::vector<std::uint8_t>& b = z.bytes;
  const Words w(b, file.swapped());
  if (b.size() < 8) fail(where, "it decompresses to " + std::to_string(b.size()) + " bytes, less than an element tag");
  if (w.at(0) != kMiMatrix)
    fail(where, "it holds an element of type " + std::to_string(w.at(0)) + ", not a variable (miMATRIX)");
  const std::size_t end = 8 + static_cast<std::size_t>(w.at(4));
  const Matrix m = parse_matrix(w, 8, std::min(end, b.size()));
  if (end > b.size())
    fail(variable_text(m, offset), "it decompresses to " + std::to_string(b.size()) + " bytes, its header claims " +
                                       std::to_string(end) + (z.complete ? "" : " (the compressed stream is cut)"));
  if (!m.problem.empty()) fail(variable_text(m, offset), m.problem);
  if (!z.complete) fail(variable_text(m, offset), "the compressed stream is cut");
  var.name = *m.name;
}

}  // namespace

std::vector<MatLayoutVariable> check_mat_layout(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::size_t size = bytes.size();
  if (size == 0) throw InputError(path, 0, "empty file (0 bytes), not a MAT file");
  static constexpr std::uint8_t kHdf5[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  const auto hdf5_at = [&](std::size_t at) { return size >= at + 8 && std::memcmp(bytes.data() + at, kHdf5, 8) == 0; };
  const bool v73_text = size >= 10 && std::memcmp(bytes.data(), "MATLAB 7.3", 10) == 0;
  if (v73_text || hdf5_at(0) || hdf5_at(512))
    throw InputError(path, 0,
                     "MAT v7.3 (HDF5) is not supported: save it as MAT v7 or v6 (MATLAB save -v7, scipy.io.savemat)");
  if (size < kHeaderBytes)
    throw InputError(path, 0,
                     "not a MAT v5 file: " + std::to_string(size) + " bytes, shorter than the 128-byte MAT v5 header");
  const bool little = bytes[126] == 'I' && bytes[127] == 'M';
  if (!little && !(bytes[126] == 'M' && bytes[127] == 'I'))
    throw InputError(path, 0, "not a MAT v5 file: no 'IM' or 'MI' endian mark at byte 126");
  const auto byte_at = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[i])); };
  const unsigned version = little ? byte_at(124) | byte_at(125) << 8u : byte_at(125) | byte_at(124) << 8u;
  if (version != 0x0100)
    throw InputError(
        path, 0, "not a MAT v5 file: header version 0x" + [&] {
          char s[8];
          std::snprintf(s, sizeof s, "%04x", version);
          return std::string(s);
        }() + ", expected 0x0100");
  const Words w(bytes, !little);

  std::vector<MatLayoutVariable> vars;
  for (std::size_t offset = kHeaderBytes; offset < size;) {
    if (offset + 8 > size)
      throw InputError(path, 0,
                       "truncated at byte " + std::to_string(size) + ": the element at byte " + std::to_string(offset) +
                           " has no complete tag");
    const std::uint32_t type = w.at(offset);
    const std::size_t n = w.at(offset + 4);
    const std::size_t end = offset + 8 + n;
    MatLayoutVariable var;
    var.offset = offset;
    if (type == kMiMatrix) {
      const Matrix m = parse_matrix(w, offset + 8, std::min(end, size));
      if (end > size)
        throw InputError(path, 0,
                         "truncated at byte " + std::to_string(size) + " inside " + variable_text(m, offset) +
                             " (it ends at byte " + std::to_string(end) + ")");
      if (!m.problem.empty()) throw InputError(path, 0, variable_text(m, offset) + " is damaged: " + m.problem);
      var.name = *m.name;
    } else if (type == kMiCompressed) {
      var.compressed = true;
      if (end > size) {
        const Inflated z = inflate_bytes(bytes.data() + offset + 8, size - offset - 8);
        const Words zw(z.bytes, !little);
        const Matrix m = z.bytes.size() >= 8 ? parse_matrix(zw, 8, z.bytes.size()) : Matrix{};
        throw InputError(path, 0,
                         "truncated at byte " + std::to_string(size) + " inside " + variable_text(m, offset) +
                             " (compressed; it ends at byte " + std::to_string(end) + ")");
      }
      check_compressed(path, w, offset, n, var);
    } else {
      throw InputError(path, 0,
                       "damaged MAT v5 file: the element at byte " + std::to_string(offset) + " has type " +
                           std::to_string(type) + ", not a variable (14) or a compressed variable (15)");
    }
    vars.push_back(std::move(var));
    offset = end;
  }
  return vars;
}

}  // namespace pdr::datasets
