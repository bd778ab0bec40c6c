// The error types of gestalt. Every failure is one of these; none is swallowed.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace gestalt {

// Base of all gestalt errors; what() is one complete, human-readable line.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad parameters given to a function: says which parameter and why.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

// An operation that cannot produce a valid result (e.g. an open mesh given to CSG).
class GeometryError : public Error {
 public:
  using Error::Error;
};

// Where in a file a ParseError happened. Text formats give line (and column when known);
// binary formats give the byte offset. Zero means "not known".
struct FileLocation {
  std::string file;
  std::uint64_t line = 0;
  std::uint64_t column = 0;
  std::uint64_t byteOffset = 0;
  bool hasByteOffset = false;
};

// A file that cannot be read: names the file, the place in it, and what was expected.
class ParseError : public Error {
 public:
  ParseError(FileLocation where, const std::string& message);
  const FileLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  FileLocation where_;
  std::string message_;
};

}  // namespace gestalt
