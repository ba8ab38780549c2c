#include "slurm_script.h"

#include <cstdio>

namespace groundhog::app {

namespace fs = std::filesystem;

std::string array_ranges(const std::vector<std::size_t>& indices) {
  std::string text;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!text.empty()) text += ',';
    text += std::to_string(indices[i]);
    if (j > i) {
      text += '-';
      text += std::to_string(indices[j]);
    }
    i = j + 1;
  }
  return text;
}

std::string slurm_time(int minutes) {
  char text[32];
  std::snprintf(text, sizeof text, "%d-%02d:%02d:00", minutes / 1440, minutes / 60 % 24, minutes % 60);
  return text;
}

std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'')
      quoted += "'\\''";
    else
      quoted += c;
  }
  return quoted + "'";
}

namespace {

// `text` as one argument of an #SBATCH line: sbatch splits the line at blanks outside quotes (a backslash
// does not keep a blank in) and ends it at a '#' outside them; within quotes a backslash escapes. Quoted
// only where it must be, so that plain lines read as written.
std::string sbatch_quoted(const std::string& text) {
  if (text.find_first_of(" \t\"'\\#") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') quoted += '\\';
    quoted += c;
  }
  return quoted + '"';
}

// A folder in a file name pattern of --output, whose '%' would start a replacement symbol.
std::string pattern_folder(const std::string& folder) {
  std::string text;
  for (char c : folder) text += c == '%' ? "%%" : std::string(1, c);
  return text;
}

// Appends piece by piece (one string built, no temporaries).
template <typename... Parts>
void append(std::string& text, const Parts&... parts) {
  (text += ... += parts);
}

}  // namespace

SlurmScripts slurm_scripts(const std::string& name, const fs::path& binary, const fs::path& sweep_file,
                           const fs::path& out, std::size_t runs, const TaskSize& size,
                           const SlurmSpec& slurm) {
  std::string limit;
  if (slurm.limit) append(limit, "%", std::to_string(*slurm.limit));
  std::string own;
  // The file's own options, their values quoted: a '#' in one would end the line for sbatch.
  for (const std::string& option : slurm.sbatch) {
    const std::size_t eq = option.find('=');
    if (eq == std::string::npos)
      append(own, "#SBATCH ", option, "\n");
    else
      append(own, "#SBATCH ", option.substr(0, eq + 1), sbatch_quoted(option.substr(eq + 1)), "\n");
  }
  const std::string logs = pattern_folder((out / "logs").string());
  const std::string job = sbatch_quoted("groundhog-" + name);
  const std::string aggregate_job = sbatch_quoted("groundhog-" + name + "-aggregate");
  const std::string bin = shell_quoted(binary.string());
  const std::string quoted_out = shell_quoted(out.string());
  const std::string sweep = shell_quoted(sweep_file.string());
  const std::string here = shell_quoted((out / "slurm").string());

  SlurmScripts s;
  append(s.array, "#!/bin/sh\n# groundhog sweep ", name, ": one task per row of manifest.csv (",
         std::to_string(runs),
         " rows).\n# Submit with submit.sh, which passes only the unfinished rows as --array.\n");
  append(s.array, "#SBATCH --job-name=", job, "\n#SBATCH --array=0-", std::to_string(runs - 1), limit,
         "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --time=", slurm_time(size.minutes),
         "\n#SBATCH --mem=", std::to_string(size.memory_mib),
         "M\n#SBATCH --output=", sbatch_quoted(logs + "/slurm-%A_%a.out"), "\n", own);
  append(s.array, "exec ", bin, " sweep ", sweep, " --out ", quoted_out,
         " --task \"$SLURM_ARRAY_TASK_ID\"\n");

  append(s.aggregate, "#!/bin/sh\n# groundhog sweep ", name,
         ": the table and plots, once every task of the array succeeded.\n#SBATCH --job-name=", aggregate_job,
         "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --time=", slurm_time(30),
         "\n#SBATCH --mem=1024M\n#SBATCH --output=", sbatch_quoted(logs + "/slurm-%j-aggregate.out"), "\n",
         own);
  append(s.aggregate, "exec ", bin, " aggregate ", quoted_out, "\n");

  append(s.submit,
         "#!/bin/sh\n"
         "# Submits the sweep's unfinished rows as a job array, and its aggregation to run once they all\n"
         "# succeeded. Run it again after a failure or a cancellation: finished rows are not submitted.\n"
         "set -eu\n");
  append(s.submit, "rows=$(", bin, " sweep ", sweep, " --out ", quoted_out, " --missing)\n");
  append(s.submit,
         "if [ -z \"$rows\" ]; then\n  echo \"every run is finished; aggregating\" >&2\n  sbatch --parsable ",
         here, "/aggregate.sbatch\n  exit 0\nfi\n");
  append(s.submit, "array=$(sbatch --parsable --array=\"$rows", limit, "\" ", here, "/sweep.sbatch)\n",
         "array=${array%%;*}\n");
  append(s.submit, "aggregate=$(sbatch --parsable --dependency=afterok:\"$array\" ", here,
         "/aggregate.sbatch)\n",
         "echo \"submitted rows $rows as job $array; aggregation as job ${aggregate%%;*}\" >&2\n",
         "echo \"$array\"\n");
  return s;
}

}  // namespace groundhog::app
