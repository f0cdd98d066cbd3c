#include "avatar/common/atomic_file.h"

#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "avatar/common/error.h"

namespace likeness {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create directory '" + dir.string() + "': " + ec.message());
  // Appending piecewise (not "." + string) sidesteps GCC 12's false -Wrestrict at -O2.
  std::string temp_name(".");
  temp_name += path.filename().string();
  temp_name += '.';
  temp_name += std::to_string(::getpid());
  temp_name += ".tmp";
  const fs::path temp = dir / temp_name;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write '" + path.string() + "': the directory is not writable");
    try {
      write(out);
    } catch (...) {
      out.close();
      fs::remove(temp, ec);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temp, ec);
      throw Error("writing '" + path.string() + "' failed (disk full?)");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw Error("cannot replace '" + path.string() + "': " + ec.message());
  }
}

void write_bytes_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path.string() + "': no such file or not readable");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("reading '" + path.string() + "' failed");
  return text.str();
}

}  // namespace likeness
