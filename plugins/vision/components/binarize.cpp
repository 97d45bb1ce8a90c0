// The binarization filters (thesis §4.2.1): three implementations of one interface, so a task
// swaps one for another in XML (or while it runs) without touching its connections.
//
//           +----------------------+
//   image ->|  binarize_<method>   |--> binary, threshold
//           +----------------------+
// The binary image is 255 on object pixels and 0 elsewhere, inside the input's region of
// interest (the rest is stale), and carries that region on; its stamp is the input's.
#include <cmath>
#include <memory>
#include <stdexcept>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/adaptive_binarizer.hpp"
#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/otsu_binarizer.hpp"
#include "agarre/failure_log.hpp"

namespace agarre::vision {
namespace {

Polarity parse_polarity(const std::string& text) {
  if (text == "dark_objects") return Polarity::dark_objects;
  if (text == "light_objects") return Polarity::light_objects;
  return Polarity::automatic;  // the parameter's choices admit nothing else
}

class BinarizeFilter : public Component {
 public:
  Status configure() override {
    try {
      binarizer_ = make_binarizer(parse_polarity(polarity_));
    } catch (const std::invalid_argument& e) {  // a combination the ranges cannot express
      return Status::refuse(e.what());
    }
    return Status::success();
  }

  void step(const StepContext&) override {
    const Image* in = image_.get();
    if (!in) return;
    Image& out = binary_.write_at(image_.stamp().time_s);
    const BinarizationResult result = binarizer_->binarize(in->pixels, out.pixels, in->region());
    if (!result.ok) {
      binary_.clear();
      failures_.failed("no binary image: " + result.reason);
      return;
    }
    failures_.succeeded();
    out.camera = in->camera;
    out.roi = in->region();
    if (!std::isnan(result.threshold)) threshold_.set(result.threshold);
  }

 protected:
  BinarizeFilter() {
    declare_parameter("polarity", polarity_, std::string("automatic"),
                      "Which pixels are objects: dark_objects (on a light background), light_objects, or "
                      "automatic (the class with fewer pixels; set it when an object may fill half the view)")
        .one_of({"dark_objects", "light_objects", "automatic"});
  }
  // Throws std::invalid_argument naming the parameter when the values are inconsistent.
  virtual std::unique_ptr<Binarizer> make_binarizer(Polarity polarity) const = 0;

 private:
  Input<Image>& image_ = declare_input<Image>("image", "Grey or colour 8-bit image (its region of interest is binarized)");
  Output<Image>& binary_ = declare_output<Image>("binary", "CV_8UC1 image: 255 object, 0 background; absent when it fails");
  Output<double>& threshold_ = declare_output<double>(
      "threshold", "Grey level separating the classes (levels above it are bright); absent for adaptive thresholds");
  std::string polarity_;
  std::unique_ptr<Binarizer> binarizer_;
  FailureLog failures_{*this};
};

class BinarizeHistogram final : public BinarizeFilter {
 public:
  BinarizeHistogram() {
    declare_parameter("smoothing_sigma", params_.smoothing_sigma_bins, 2.0,
                      "Gaussian smoothing of the grey-level histogram before the modes are sought")
        .range(0.0, 32.0)
        .units("grey levels");
    declare_parameter("min_mode_separation", params_.min_mode_separation, 16,
                      "Two modes closer than this are not bimodal")
        .range(1, 255)
        .units("grey levels");
    declare_parameter("max_valley_ratio", params_.max_valley_ratio, 0.5,
                      "Largest height of the valley, as a fraction of the lower mode's peak")
        .range(0.0, 1.0);
    declare_parameter("min_mode_fraction", params_.min_mode_fraction, 0.001,
                      "Fraction of the pixels the smaller class must hold to count as a mode")
        .range(0.0, 0.5);
  }

 private:
  std::unique_ptr<Binarizer> make_binarizer(Polarity polarity) const override {
    return std::make_unique<HistogramValleyBinarizer>(params_, polarity);
  }
  HistogramValleyParams params_;
};

class BinarizeOtsu final : public BinarizeFilter {
 private:
  std::unique_ptr<Binarizer> make_binarizer(Polarity polarity) const override {
    return std::make_unique<OtsuBinarizer>(polarity);
  }
};

class BinarizeAdaptive final : public BinarizeFilter {
 public:
  BinarizeAdaptive() {
    declare_parameter("block_size", params_.block_size, 101,
                      "Side of the square neighbourhood whose mean is the local threshold (odd)")
        .range(3, 4095)
        .units("px");
    declare_parameter("offset", params_.offset, 10.0,
                      "How far from the local mean a pixel must be to count as object")
        .range(0.0, 255.0)
        .units("grey levels");
    declare_parameter("local_mean", local_mean_, std::string("box"),
                      "Weighting of the neighbourhood: box (running sum, cost independent of the block) or gaussian")
        .one_of({"box", "gaussian"});
  }

 private:
  std::unique_ptr<Binarizer> make_binarizer(Polarity polarity) const override {
    AdaptiveParams params = params_;
    params.local_mean = local_mean_ == "gaussian" ? LocalMean::gaussian : LocalMean::box;
    return std::make_unique<AdaptiveBinarizer>(params, polarity);
  }
  AdaptiveParams params_;
  std::string local_mean_;
};

}  // namespace
}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::BinarizeHistogram, "vision.binarize_histogram",
                 "Thresholds a bimodal image at the valley of its smoothed histogram (thesis §4.2.1); reports when it is not bimodal.")
AGARRE_COMPONENT(agarre::vision::BinarizeOtsu, "vision.binarize_otsu",
                 "Thresholds an image with Otsu's method: the same ports as vision.binarize_histogram.")
AGARRE_COMPONENT(agarre::vision::BinarizeAdaptive, "vision.binarize_adaptive",
                 "Thresholds against the local mean, for uneven light: the same ports as vision.binarize_histogram.")
