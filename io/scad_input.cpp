#include "io/scad_input.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "kernel/core/error.h"

extern char** environ;

namespace gestalt {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error("cannot open '" + p.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// FNV-1a, 64 bits, over the parts with separators.
std::string Key(const std::vector<std::string>& parts) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string& s : parts) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

fs::path CacheDirectory(const ScadOptions& o) {
  if (!o.cacheDirectory.empty()) return o.cacheDirectory;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "gestalt" / "scad";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "gestalt" / "scad";
  return fs::temp_directory_path() / "gestalt-scad";
}

// Runs `argv` with stdout and stderr into `log`; the exit status, or -1 when it could not start
// (errno kept).
int Run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The files a run read, from OpenSCAD's make rule (-d): "target: \\\n\tfile \\\n ..." with
// spaces in names escaped as "\\ ". Relative names are made absolute against the current
// folder, where openscad ran.
std::vector<std::string> ReadDependencies(const fs::path& rule) {
  std::vector<std::string> files;
  std::string text = ReadAll(rule), token;
  bool targetDone = false;
  auto finish = [&]() {
    if (token.empty()) return;
    if (!targetDone) {
      targetDone = token.back() == ':';
    } else {
      files.push_back(fs::absolute(token).string());
    }
    token.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
      token += ' ';
      ++i;
    } else if (c == '\\' || std::isspace(static_cast<unsigned char>(c))) {
      finish();
    } else {
      token += c;
    }
  }
  finish();
  return files;
}

// The hash of every dependency's content (a missing file counts as missing).
std::string DependencyDigest(const std::vector<std::string>& files) {
  std::vector<std::string> parts;
  for (const std::string& f : files) {
    std::error_code ec;
    parts.push_back(f);
    parts.push_back(fs::is_regular_file(f, ec) ? ReadAll(f) : std::string("\0missing", 8));
  }
  return Key(parts);
}

// True when the cached entry's recorded dependencies (first line: their digest, then one file
// a line) still have the content they had when it was exported.
bool DependenciesUnchanged(const fs::path& record) {
  std::ifstream in(record);
  std::string digest, line;
  if (!std::getline(in, digest)) return false;
  std::vector<std::string> files;
  while (std::getline(in, line))
    if (!line.empty()) files.push_back(line);
  return DependencyDigest(files) == digest;
}

}  // namespace

bool IsScadPath(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".scad";
}

std::string ExportScadCsg(const std::string& scadPath, const ScadOptions& options) {
  const std::string content = ReadAll(scadPath);
  std::vector<std::string> keyParts{content, options.openscad, fs::absolute(scadPath).parent_path().string()};
  for (const auto& [name, value] : options.defines) keyParts.push_back(name + "=" + value);
  const fs::path dir = fs::absolute(CacheDirectory(options));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the cache directory '" + dir.string() + "': " + ec.message());
  const fs::path csg = dir / (Key(keyParts) + ".csg");
  const fs::path record = dir / (Key(keyParts) + ".deps");
  if (fs::exists(csg) && DependenciesUnchanged(record)) return csg.string();
  const std::string stem = csg.stem().string() + "." + std::to_string(getpid());
  const fs::path temporary = dir / (stem + ".tmp.csg"), log = dir / (stem + ".log"), rule = dir / (stem + ".d");
  std::vector<std::string> argv{options.openscad, "-o", temporary.string(), "-d", rule.string()};
  for (const auto& [name, value] : options.defines) argv.insert(argv.end(), {"-D", name + "=" + value});
  argv.push_back(scadPath);
  const int rc = Run(argv, log);
  if (rc < 0) {
    const int why = errno;
    fs::remove(log, ec);
    if (why == ENOENT) {
      throw Error(scadPath + ": reading .scad files needs OpenSCAD: '" + options.openscad +
                  "' was not found on PATH (Debian package 'openscad': apt-get install openscad)");
    }
    throw Error(scadPath + ": cannot run '" + options.openscad + "': " + std::strerror(why));
  }
  std::istringstream output(ReadAll(log));
  fs::remove(log, ec);
  std::string line, errors;
  while (std::getline(output, line)) {
    if (line.rfind("ERROR:", 0) == 0 || line.rfind("Parser error", 0) == 0) {
      errors += (errors.empty() ? "" : "; ") + line;
    } else if (line.rfind("WARNING:", 0) == 0 || line.rfind("DEPRECATED:", 0) == 0) {
      if (options.warn) {
        options.warn("OpenSCAD: " + line);
      } else {
        std::fprintf(stderr, "%s: OpenSCAD: %s\n", scadPath.c_str(), line.c_str());
      }
    }
  }
  if (rc != 0 || !fs::exists(temporary)) {
    fs::remove(temporary, ec);
    fs::remove(rule, ec);
    throw Error(scadPath + ": OpenSCAD failed (exit " + std::to_string(rc) + ")" + (errors.empty() ? "" : ": " + errors));
  }
  if (!errors.empty()) {  // OpenSCAD exported what it could evaluate; its errors are reported
    if (options.warn) {
      options.warn("OpenSCAD: " + errors);
    } else {
      std::fprintf(stderr, "%s: OpenSCAD: %s\n", scadPath.c_str(), errors.c_str());
    }
  }
  // The files the model read (includes, uses, imports), with their digest: a later change to
  // any of them makes the entry stale. Written before the .csg, so a .csg has its record.
  std::vector<std::string> files = fs::exists(rule) ? ReadDependencies(rule) : std::vector<std::string>{};
  fs::remove(rule, ec);
  {
    const fs::path tmpRecord = dir / (stem + ".tmp.deps");
    std::ofstream out(tmpRecord);
    out << DependencyDigest(files) << "\n";
    for (const std::string& f : files) out << f << "\n";
    out.close();
    if (!out) throw Error("cannot write '" + tmpRecord.string() + "'");
    fs::rename(tmpRecord, record, ec);
    if (ec) throw Error("cannot write '" + record.string() + "': " + ec.message());
  }
  fs::rename(temporary, csg, ec);
  if (ec) throw Error("cannot write '" + csg.string() + "': " + ec.message());
  return csg.string();
}

CsgDesign ReadScadDesign(const std::string& scadPath, const ScadOptions& scad, const CsgReadOptions& csg) {
  ScadOptions o = scad;
  if (!o.warn && csg.warn) o.warn = csg.warn;
  const std::string csgPath = ExportScadCsg(scadPath, o);
  const std::string base = fs::path(scadPath).parent_path().string();
  CsgReadOptions read = csg;
  read.nonFiniteAsUndef = false;  // the .scad's own numbers, as OpenSCAD evaluates the .scad
  return ReadCsgDesignFromMemory(ReadAll(csgPath), csgPath, base.empty() ? "." : base, read);
}

Solid ReadScadSolid(const std::string& scadPath, const ScadOptions& scad, const CsgReadOptions& csg) {
  return EvaluateCsgDesign(ReadScadDesign(scadPath, scad, csg), scadPath, csg);
}

}  // namespace gestalt
