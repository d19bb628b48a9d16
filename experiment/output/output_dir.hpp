#pragma once
// Checks on the run folder, done before any work so that nothing is lost,
// and the replacement of an earlier run by --overwrite (docs/cli.md, "Run folder").
#include <string>

#include "experiment/files/exclusive_lock.hpp"

namespace serene {

// Creates `path` (and its parents) if needed and proves it writable. Refuses
// an existing non-empty folder unless `overwrite`, a path that is not a folder
// (nor a symbolic link to one), and a folder where a run file's name (see
// is_run_file) is taken by anything but a regular file. Removes nothing.
// Throws std::runtime_error.
void prepare_output_dir(const std::string& path, bool overwrite);

// The run's hold on its folder `path` (it exists), for as long as the run
// lasts: a second run, a --resume or an --overwrite of it meanwhile would
// race it for the files (and remove its temporaries). Throws
// std::runtime_error "--out DIR is in use by another run" if a process holds
// it. On a file system without locks on folders (NFS) the run goes on unlocked.
ExclusiveLock lock_run_folder(const std::string& path);

// The names a run writes into its folder: config.json, summary.json,
// checkpoint.bin, every *.csv, and the temporaries of their atomic writes.
// The readers of a run folder take every *.csv in it as the run's.
bool is_run_file(const std::string& name);

// --overwrite, at the start of the new run: removes the earlier run's files
// from `dir` (a folder that holds config.json), checkpoint.bin first, then
// summary.json, then the rest but config.json, which the new run's replaces
// by rename. A crash in between leaves an unfinished earlier run, never a mix
// of two runs. Files that are not run files stay.
void remove_earlier_run(const std::string& dir);

// The file the results of --eval go to: `path`, or the file a symbolic link
// names. Refuses an existing file unless `overwrite`, a missing or unwritable
// parent folder, and anything but a regular file (a folder, a device such as
// /dev/stdout, a FIFO, a socket, a dangling link), which a rename would replace.
std::string check_output_file(const std::string& path, bool overwrite);

}  // namespace serene
