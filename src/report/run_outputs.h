// What a finished run leaves behind: its result files (each written atomically) and the summary
// lines printed at its end. The last stage of the pipeline, shared by the tools.
#ifndef IPVF_REPORT_RUN_OUTPUTS_H_
#define IPVF_REPORT_RUN_OUTPUTS_H_

#include <map>
#include <string>
#include <vector>

#include "pipeline/field_pipeline.h"

namespace ipvf {

struct OutputOptions {
  bool write_ply = true;  // param.ply and quads.ply next to the OBJ files (MeshLab)
};

// Writes initial_field.rawfield into the folder `dir` (which must exist): the first file of a
// run, written before the solve.
bool WriteInitialField(const MeshInput& input, const InitialFieldResult& initial,
                       const std::string& dir, std::string* error);

// Writes the result files of a finished run into `dir`, each atomically: field.rawfield; with a
// parameterization param.obj [param.ply], singularities.sings, seams.txt; with the integer-grid
// map igm.obj, quads.obj [quads.ply]; constraints.txt when constraints were generated; run.flags
// (`flags` as --name=value lines) and report.json. `names` gets the files written, in order.
// False with a one-line message at the first file that cannot be written.
bool WriteRunOutputs(const FieldInputs& inputs, const FieldRun& run, const OutputOptions& options,
                     const std::map<std::string, std::string>& flags, double seconds,
                     const std::string& dir, std::vector<std::string>* names, std::string* error);

struct SummaryLine {
  bool to_stderr = false;
  std::string text;  // without the tool's "name: " prefix
};
// The lines ipvf prints at the end of a run: the outcome, the curl, the parameterization (or why
// there is none), the integer-grid map and the quads; the file list is the caller's (it knows the
// folder and the pictures).
std::vector<SummaryLine> RunSummaryLines(const FieldRun& run, double seconds,
                                         double quad_time_limit_s);

}  // namespace ipvf

#endif  // IPVF_REPORT_RUN_OUTPUTS_H_
