#include "framework/core/DisplayOnly.h"

#include <array>

namespace flexgraph::display {

namespace {

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view s) {
    for (std::string_view x : list)
        if (x == s)
            return true;
    return false;
}

} // namespace

bool isDisplayAttribute(std::string_view a) {
    // Every SOFA Data named show* or draw* is grouped "Visualization" by SOFA itself.
    if (a.rfind("show", 0) == 0 || a.rfind("draw", 0) == 0)
        return true;
    static constexpr std::array<std::string_view, 7> others = {
        "color", "springColor", "arrowSizeCoef", "displayFlags", "sphereRadius", "pointSize", "lineWidth"};
    return contains(others, a);
}

bool isDisplayTag(std::string_view t) {
    // LineAxis is SOFA's current name of OglLineAxis.
    // The *ButtonSetting tags set what SOFA's GUI mouse does.
    static constexpr std::array<std::string_view, 22> tags = {"VisualStyle",
                                                              "DefaultVisualManagerLoop",
                                                              "LightManager",
                                                              "DirectionalLight",
                                                              "SpotLight",
                                                              "PositionalLight",
                                                              "InteractiveCamera",
                                                              "OglSceneFrame",
                                                              "OglLabel",
                                                              "OglGrid",
                                                              "BackgroundSetting",
                                                              "ClipPlane",
                                                              "OglLineAxis",
                                                              "VisualGrid",
                                                              "OglColorMap",
                                                              "OglViewport",
                                                              "ViewerSetting",
                                                              "VisualManagerPass",
                                                              "LineAxis",
                                                              "ConstraintAttachButtonSetting",
                                                              "AttachBodyButtonSetting",
                                                              "FixPickedParticleButtonSetting"};
    return contains(tags, t);
}

bool isInertSofaAttribute(std::string_view a) {
    static constexpr std::array<std::string_view, 9> inert = {
        "bbox",      "componentState", "threadSafeVisitor", "computeBoundingBox",    "reserve",
        "listening", "printLog",       "sleeping",          "canChangeSleepingState"};
    return contains(inert, a);
}

} // namespace flexgraph::display
