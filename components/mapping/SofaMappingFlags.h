#pragma once
/// SOFA's mapping flags (BaseMapping's mapForces, mapMasses, mapConstraints
/// and isMechanical). flexgraph pulls every force, mass and (refused)
/// constraint on a mapped state back to its input, so the flags are read
/// only where they change nothing: on a mapping into a visual model, which
/// carries none (SOFA's scenes write them there). On a mechanical output a
/// false flag is an error rather than a silent difference.

#include "framework/core/Data.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

class SofaMappingFlags {
public:
    explicit SofaMappingFlags(Base* owner)
        : d_mapForces{owner, "mapForces", true, "SOFA's flag: forces on the output reach the input"}
        , d_mapMasses{owner, "mapMasses", true, "SOFA's flag: masses on the output reach the input"}
        , d_mapConstraints{owner, "mapConstraints", true, "SOFA's flag: constraints on the output reach the input"}
        , d_isMechanical{owner, "isMechanical", true, "SOFA's flag: the mapping takes part in the mechanics"} {}

    /// Throws ComponentError when a flag is false on a mechanical output.
    void check(const Mapping& mapping) const {
        if (!mapping.outputIsMechanical())
            return;
        for (const Data<bool>* flag : {&d_mapForces, &d_mapMasses, &d_mapConstraints, &d_isMechanical})
            if (!flag->value())
                throw ComponentError(flag->name() + "=false on the mechanical output " +
                                     mapping.output().mappedComponent().path() +
                                     ": flexgraph maps every force and mass on a mapped state to its input; "
                                     "remove the flag, or map into a visual model");
    }

private:
    Data<bool> d_mapForces, d_mapMasses, d_mapConstraints, d_isMechanical;
};

/// SOFA's geometricStiffness choice of a nonlinear mapping: None (0) leaves
/// sum_i g_i d2phi_i out of the Hessian; Exact, and SOFA's Stabilized (1, 2),
/// put it in exactly (flexgraph's Newton handles an indefinite Hessian).
class GeometricStiffnessChoice {
public:
    GeometricStiffnessChoice(Base* owner, const char* sofaDefault)
        : d_choice{owner, "geometricStiffness", sofaDefault,
                   "None, or Exact: the second derivative of the mapping in the Hessian (SOFA's Stabilized and "
                   "1, 2 are read as Exact: flexgraph's Newton handles an indefinite Hessian)",
                   rules::oneOf({"None", "Exact", "Stabilized", "0", "1", "2"})} {}

    bool on() const { return d_choice.value() != "None" && d_choice.value() != "0"; }

private:
    Data<std::string> d_choice;
};

} // namespace flexgraph
