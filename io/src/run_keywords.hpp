#pragma once
// The keywords of the run as a whole: *TITLE, *CONTROL_TERMINATION,
// *CONTROL_TIMESTEP, *DATABASE_GLSTAT, *DATABASE_BINARY_D3PLOT,
// *DEFINE_CURVE, *LOAD_BODY_X/Y/Z, *DEMFEM_MEASURE_REGION, read into the
// WorldModel's title, time control, output schedule, loading and
// measurement regions. The fields are in docs/keywords.md.
#include <cstdint>
#include <vector>

#include "demfem/world/world_model.hpp"
#include "keyword_family.hpp"

namespace demfem::io {

class RunKeywords : public KeywordFamily {
 public:
  RunKeywords(std::string file, world::WorldModel& model) : KeywordFamily(std::move(file)), model_(model) {}
  bool read(const KeywordBlock& b) override;
  // Resolves the body loads' curves.
  void build();
  // The deck must end somewhere: a positive ENDTIM.
  void require_end_time() const;

 private:
  struct BodyLoadCard {
    int axis;
    int64_t lcid;
    double sf;
    Where where;
  };
  void termination(const KeywordBlock& b);
  void timestep(const KeywordBlock& b);
  void database(const KeywordBlock& b, double& dt);
  void curve(const KeywordBlock& b, bool titled);
  void body_load(const KeywordBlock& b, int axis);
  void measure_region(const KeywordBlock& b);
  void runrsf(const KeywordBlock& b);

  world::WorldModel& model_;
  std::vector<BodyLoadCard> body_cards_;
};

}  // namespace demfem::io
