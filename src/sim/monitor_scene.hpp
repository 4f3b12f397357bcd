#pragma once
// The static part of the monitor scene graph (internal): lights, field, sky box, goals, the four
// border boxes and the field's fixed transform nodes, exactly as rcssserver3d 0.7.x sends them
// (recorded in the fixtures, monitor/00_full_state.sexp and 01_delta.sexp), so that a monitor
// (RoboViz, rcssmonitor3d) sees the same scene as with the real server. The ball and the robots
// follow (monitor.cpp).
#include <string_view>

namespace gaitswarm::sim::detail {

/// The 35 static top-level nodes of a full state, in the server's order.
inline constexpr std::string_view kStaticSceneFull =
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -10 10 10 1)(nd Light (setDiffuse 1 1 1 1) (setAmbient 0.8 "
    "0.8 0.8 1) (setSpecular 0.1 0.1 0.1 1)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 10 -10 10 1)(nd Lig"
    "ht (setDiffuse 1 1 1 1) (setAmbient 0 0 0 1) (setSpecular 0.1 0.1 0.1 1)))(nd TRF (SLT -1 -8.742"
    "28e-08 -3.82137e-15 0 0 -4.37114e-08 1 0 -8.74228e-08 1 4.37114e-08 -0 0 0 0 1)(nd StaticMesh (s"
    "etVisible 1) (load models/naosoccerfield.obj) (sSc 2.5 1 2.5)(resetMaterials None_rcs-naofield.p"
    "ng)))(nd TRF (SLT -1 -8.74228e-08 -3.82137e-15 0 0 -4.37114e-08 1 0 -8.74228e-08 1 4.37114e-08 -"
    "0 0 0 0 1)(nd StaticMesh (setVisible 1) (load models/skybox.obj) (sSc 10 10 10)(resetMaterials M"
    "aterial_skyrender_0001.tif Material_skyrender_0002.tif Material_skyrender_0003.tif Material_skyr"
    "ender_0004.tif Material_skyrender_0005.tif Material_skyrender_0006.tif)))(nd TRF (SLT 1 0 0 0 0 "
    "1 0 0 0 0 1 0 -15.3 0 0.4 1)(nd TRF (SLT -4.37114e-08 1 4.37114e-08 0 0 -4.37114e-08 1 0 1 4.371"
    "14e-08 1.91069e-15 0 0.3 0 -0.4 1)(nd StaticMesh (setVisible 1) (setTransparent) (load models/le"
    "ftsoccergoal.obj) (sSc 2.18 0.88 0.68)(resetMaterials naogoalnet yellow)))(nd TRF (SLT 1 0 0 0 0"
    " 1 0 0 0 0 1 0 0 -1.07 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 1.07 0 1))(nd TRF (SLT 1 0 0 "
    "0 0 1 0 0 0 0 1 0 -0.28 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0.42 1))(nd TRF (SLT 1 0"
    " 0 0 0 1 0 0 0 0 1 0 0.3 1.05 0.4 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0.3 -1.05 0.4 1)))(nd "
    "TRF (SLT -1 -8.74228e-08 -0 -0 8.74228e-08 -1 0 0 0 0 1 0 15.3 0 0.4 1)(nd TRF (SLT -4.37114e-08"
    " 1 4.37114e-08 0 0 -4.37114e-08 1 0 1 4.37114e-08 1.91069e-15 0 0.3 0 -0.4 1)(nd StaticMesh (set"
    "Visible 1) (setTransparent) (load models/rightsoccergoal.obj) (sSc 2.18 0.88 0.68)(resetMaterial"
    "s naogoalnet sky-blue)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 -1.07 0 1))(nd TRF (SLT 1 0 0 0 0"
    " 1 0 0 0 0 1 0 0 1.07 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -0.28 0 0 1))(nd TRF (SLT 1 0 0 "
    "0 0 1 0 0 0 0 1 0 0 0 0.42 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0.3 1.05 0.4 1))(nd TRF (SLT "
    "1 0 0 0 0 1 0 0 0 0 1 0 0.3 -1.05 0.4 1)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -24.99 0 0 1)(nd "
    "SMN (setVisible 1) (load StdUnitBox) (sSc 1 51 1) (sMat matGrey)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0"
    " 0 1 0 24.99 0 0 1)(nd SMN (setVisible 1) (load StdUnitBox) (sSc 1 51 1) (sMat matGrey)))(nd TRF"
    " (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 25 0 1)(nd SMN (setVisible 1) (load StdUnitBox) (sSc 50.98 1 1) "
    "(sMat matGrey)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 -25 0 1)(nd SMN (setVisible 1) (load StdU"
    "nitBox) (sSc 50.98 1 1) (sMat matGrey)))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -15 10 0 1))(nd TRF"
    " (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -15 -10 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 15 10 0 1))(nd T"
    "RF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 15 -10 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TR"
    "F (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (S"
    "LT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1"
    " 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0"
    " 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0"
    " 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0"
    " 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0"
    " 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1"
    " 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0"
    " 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0"
    " 1))(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))";

/// The same 35 nodes in the first delta after a full state (nothing of them moves; the server
/// repeats the visibility once, monitor/01_delta.sexp).
inline constexpr std::string_view kStaticSceneFirstDelta =
    "(nd(nd))(nd(nd))(nd(nd StaticMesh (setVisible 1)))(nd(nd StaticMesh (setVisible 1)))(nd(nd(nd St"
    "aticMesh (setVisible 1)))(nd)(nd)(nd)(nd)(nd)(nd))(nd(nd(nd StaticMesh (setVisible 1)))(nd)(nd)("
    "nd)(nd)(nd)(nd))(nd(nd SMN (setVisible 1)))(nd(nd SMN (setVisible 1)))(nd(nd SMN (setVisible 1))"
    ")(nd(nd SMN (setVisible 1)))(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)"
    "(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)";

/// The same 35 nodes in every later delta (monitor/02_delta.sexp).
inline constexpr std::string_view kStaticSceneDelta =
    "(nd(nd))(nd(nd))(nd(nd StaticMesh))(nd(nd StaticMesh))(nd(nd(nd StaticMesh))(nd)(nd)(nd)(nd)(nd)"
    "(nd))(nd(nd(nd StaticMesh))(nd)(nd)(nd)(nd)(nd)(nd))(nd(nd SMN))(nd(nd SMN))(nd(nd SMN))(nd(nd S"
    "MN))(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)(nd)"
    "(nd)(nd)";

}  // namespace gaitswarm::sim::detail
