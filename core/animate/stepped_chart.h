#pragma once
// What an inflation needs of a chart (disk_parametrisation.h, cylinder_parametrisation.h):
// its factorisation stepped over frames, then the chart itself.
namespace bcs {

class SteppedChart {
 public:
  virtual ~SteppedChart() = default;
  // Factorises for about budget_ms; true once the chart is computed.
  virtual bool prepare(double budget_ms) = 0;
  virtual double prepare_progress() const = 0;
  virtual bool ready() const = 0;
};

}  // namespace bcs
