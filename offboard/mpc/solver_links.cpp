// offboard/mpc/solver_links.cpp — the links hrp2-mpc can be built with.
#include <cstdio>
#include <memory>

#include "offboard/mpc/inprocess_robot.h"
#include "offboard/mpc/solver_end.h"
#if HRP2_HAVE_DDS
#include "drivers/dds/dds_link.h"
#include "offboard/mpc/status_publisher.h"
#endif

namespace hrp2::mpc {
namespace {

Expected<std::unique_ptr<SolverEnd>> makeInProcess(std::string_view args, const SolverLinkContext& ctx) {
  if (!args.empty()) {
    return makeError(ErrorCode::kInvalid,
                     "--link=inprocess takes no arguments (the robot's settings: --sim, --duration, --plant-lag, --tracking and hrp2-rt's robot flags)");
  }
  auto r = InProcessRobot::create(ctx.inprocess);
  if (!r) return r.error();
  return std::unique_ptr<SolverEnd>(std::move(r.value()));
}

#if HRP2_HAVE_DDS
// hrp2-rt at the other end of a DDS link; the operator's targets come on its
// topic; each cycle's status goes to observers (hrp2-view) when its writer
// could be made (best-effort, on a participant of its own).
class DdsSolverEnd final : public SolverEnd {
 public:
  DdsSolverEnd(std::unique_ptr<dds::DdsSolverLink> link, std::string spec,
               std::unique_ptr<dds::DdsSolverStatusWriter> status)
      : link_(std::move(link)), spec_(std::move(spec)), status_writer_(std::move(status)) {
    if (status_writer_) status_ = std::make_unique<StatusPublisher>(*status_writer_);
  }
  policy::StateSource& states() override { return *link_; }
  policy::PolicySink& policies() override { return *link_; }
  policy::TargetSource* targets() override { return link_.get(); }
  std::string describe() const override { return "the robot on " + spec_; }
  Status start() override { return Status::Ok(); }
  bool finished() const noexcept override { return false; }
  void close() override { link_->close(); }
  CycleObserver* observer() override { return status_.get(); }
  Status finish(std::FILE* out) override {
    close();
    std::fprintf(out, "hrp2-mpc: %llu policies sent over %s\n", static_cast<unsigned long long>(link_->policiesSent()),
                 spec_.c_str());
    return Status::Ok();
  }
  void summarize(rt::SummaryFields& f) const override { f.add("policies_sent", link_->policiesSent()); }

 private:
  std::unique_ptr<dds::DdsSolverLink> link_;
  std::string spec_;
  std::unique_ptr<dds::DdsSolverStatusWriter> status_writer_;
  std::unique_ptr<StatusPublisher> status_;
};

Expected<std::unique_ptr<SolverEnd>> makeDds(std::string_view args, const SolverLinkContext&) {
  const std::string spec = args.empty() ? std::string("dds") : "dds:" + std::string(args);
  auto opts = dds::parseDdsSpec(spec, "solver");
  if (!opts) return makeError(ErrorCode::kInvalid, opts.error().message);
  auto link = dds::makeDdsSolverLink(*opts);
  if (!link) return makeError(ErrorCode::kUnavailable, "DDS: " + link.error().message);
  // Without a status writer the solver runs as before (observers see less).
  auto status = dds::makeDdsSolverStatusWriter(*opts);
  if (!status) std::fprintf(stderr, "hrp2-mpc: no status for observers: %s\n", status.error().message.c_str());
  return std::unique_ptr<SolverEnd>(std::make_unique<DdsSolverEnd>(std::move(link.value()), spec,
                                                                   status ? std::move(status.value()) : nullptr));
}
#endif

}  // namespace

void registerSolverLinks(SolverLinkRegistry& registry) {
  registry.add("inprocess", "the robot-side runtime on the lockstep MuJoCo plant, in this process", makeInProcess);
#if HRP2_HAVE_DDS
  registry.add("dds", "hrp2-rt over Cyclone DDS (domain=N,config=loopback|two-machine|FILE,security=DIR,...)", makeDds);
#endif
}

}  // namespace hrp2::mpc
