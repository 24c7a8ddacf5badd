#pragma once
// Small checked HDF5 write helpers shared by ResultsFile, so it reads as "what goes where"
// rather than as property lists and dataspaces. Every failure throws (see h5_handle.hpp).

#include "io/h5_handle.hpp"

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace periship::io {

// True if `name` is a link in group `loc`.
bool h5_exists(hid_t loc, const std::string& name, const std::filesystem::path& file);

// Opens group `loc/name`, creating it first if it is missing.
H5Handle open_or_create_group(hid_t loc, const std::string& name, const std::filesystem::path& file);

// Creates dataset `loc/name` of `type` (a native type, used for memory and file) with the given
// dimensions and writes `data` (row-major, product(dims) elements). Fails if it exists.
void write_dataset(hid_t loc, const std::string& name, hid_t type, std::initializer_list<hsize_t> dims, const void* data,
                   const std::filesystem::path& file);

// Scalar / string attributes on `loc`; an existing attribute of that name is replaced.
void write_attribute(hid_t loc, const std::string& name, double value, const std::filesystem::path& file);
void write_attribute(hid_t loc, const std::string& name, std::int64_t value, const std::filesystem::path& file);
void write_attribute(hid_t loc, const std::string& name, const std::string& value, const std::filesystem::path& file);
// A 1-D array of fixed-length, NUL-padded strings (e.g. the column order of a history table).
void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values,
                     const std::filesystem::path& file);

}  // namespace periship::io
