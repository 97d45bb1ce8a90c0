// The component contract: declared ports and parameters, kinds, interface comparison.
#include <catch2/catch.hpp>

#include "agarre/component.hpp"

using namespace agarre;

namespace {
class Smoother final : public Component {
 public:
  Smoother() {
    declare_parameter("sigma", sigma, 1.5, "Gaussian sigma").range(0.0, 10.0).units("px");
    declare_parameter("m", m, 3, "Sampling step").range(1, 100);
    declare_parameter("method", method, std::string("gauss"), "Kernel").one_of({"gauss", "box"});
    declare_parameter("closed", closed, true, "Closed contour");
    declare_parameter("weights", weights, std::vector<double>{1, 1}, "Weights");
  }
  Status configure() override {
    if (method == "box" && sigma > 5) return Status::refuse("a box kernel needs sigma <= 5");
    return Status::success();
  }
  void step(const StepContext&) override {}
  Input<double>& in = declare_input<double>("in", "raw");
  Output<double>& out = declare_output<double>("out", "smoothed");
  double sigma;
  int m;
  std::string method;
  bool closed;
  std::vector<double> weights;
};

class NoPorts final : public Component {
 public:
  void step(const StepContext&) override {}
};

class TwiceDeclared final : public Component {
 public:
  void step(const StepContext&) override {}
  Input<double>& a = declare_input<double>("a", "");
  Input<double>& b = declare_input<double>("a", "");
};
}  // namespace

TEST_CASE("parameters take their defaults and bind to members", "[component]") {
  Smoother s;
  CHECK(s.sigma == 1.5);
  CHECK(s.m == 3);
  CHECK(s.method == "gauss");
  CHECK(s.closed);
  REQUIRE_FALSE(s.set_parameter_text("sigma", "2.5"));
  CHECK(s.sigma == 2.5);
  CHECK(std::get<double>(s.parameter("sigma")) == 2.5);
  REQUIRE_FALSE(s.set_parameter_text("m", "7"));
  CHECK(s.m == 7);
  REQUIRE_FALSE(s.set_parameter("closed", ParamValue{false}));
  CHECK_FALSE(s.closed);
  REQUIRE_FALSE(s.set_parameter_text("weights", "0.2 0.8"));
  CHECK(s.weights == std::vector<double>{0.2, 0.8});
}

TEST_CASE("refused parameter values leave the member unchanged", "[component]") {
  Smoother s;
  auto e = s.set_parameter_text("sigma", "11");
  REQUIRE(e);
  CHECK(e->message == "value 11 is out of range [0, 10] px");
  CHECK(s.sigma == 1.5);
  e = s.set_parameter_text("nope", "1");
  REQUIRE(e);
  CHECK(e->message == "no parameter named 'nope'");
  e = s.set_parameter("m", ParamValue{2.0});
  REQUIRE(e);
  CHECK(e->message == "expects a int, got a double");
}

TEST_CASE("configure can refuse a combination of parameters with a message", "[component]") {
  Smoother s;
  REQUIRE_FALSE(s.set_parameter_text("method", "box"));
  REQUIRE_FALSE(s.set_parameter_text("sigma", "6"));
  const Status st = s.configure();
  CHECK_FALSE(st.ok);
  CHECK(st.message == "a box kernel needs sigma <= 5");
}

TEST_CASE("the kind follows from the interfaces", "[component]") {
  Smoother s;
  const auto info = s.interface_info();
  CHECK(info.kind() == ComponentKind::filter);
  REQUIRE(info.inputs.size() == 1);
  CHECK(info.inputs[0].type_name == "double");
  CHECK(info.parameters.size() == 5);
  CHECK(info.find_parameter("sigma")->unit == "px");
  CHECK(NoPorts().interface_info().kind() == ComponentKind::sensor);
}

TEST_CASE("a port declared twice is a programming error reported by name", "[component]") {
  CHECK_THROWS_WITH(TwiceDeclared(), "input 'a' is declared twice");
}

TEST_CASE("interface_differences names every difference", "[component]") {
  Smoother a, b;
  CHECK(interface_differences(a.interface_info(), b.interface_info()).empty());
  auto expected = a.interface_info();
  expected.outputs[0].type_name = "agarre.Image";
  expected.parameters.pop_back();
  const auto d = interface_differences(expected, b.interface_info());
  REQUIRE(d.size() == 2);
  CHECK(d[0] == "output 'out' has type double v1 (8 bytes), expected agarre.Image v1 (8 bytes)");
  CHECK(d[1] == "parameter 'weights' is not declared");
}
