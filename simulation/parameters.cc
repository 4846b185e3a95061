#include "simulation/parameters.h"

#include "particles/hcp_lattice.h"
#include "simulation/fnv1a.h"
#include "simulation/input_error.h"
#include "simulation/parameter_file.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floe::simulation
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::MultipleSelection;
  using dealii::Patterns::Selection;

  const std::vector<std::pair<std::string, std::string>> &known_effects()
  {
    static const std::vector<std::pair<std::string, std::string>> e = {
      {"bonds", "parallel bonds between touching particles (paper eqs 13-16)"},
      {"contact", "DES contact between unbonded particles (eq 10, Table 1)"},
      {"gravity", "gravity acting on the DS mass (9.81 m/s^2, -z)"},
      {"walls", "analytic rigid walls: loading plates, rollers, indenters (eq 9)"},
      {"sph", "SPH part of every DS ice particle on its node (paper §2.1, §3.2)"},
      {"hydrostatic water", "still water: cap buoyancy, linear + quadratic drag, added mass"},
      {"sph water", "a tank of SPH water particles with dynamic boundary particles"},
      {"structure", "the deal.II structure of subsection Structure; particles touch its contact groups"}};
    return e;
  }

  void declare_parameters(ParameterHandler &prm)
  {
    std::string effect_names;
    for (const auto &e : known_effects())
      effect_names += (effect_names.empty() ? "" : "|") + e.first;

    prm.enter_subsection("Scene");
    prm.declare_entry("Effects", "bonds, contact, gravity, walls",
                      MultipleSelection(effect_names),
                      "The physics this scene switches on; nothing else is built or "
                      "stepped. bonds: parallel bonds; contact: DES particle contact; "
                      "gravity: -9.81 m/s^2 along z; walls: analytic loading walls; sph: "
                      "an SPH part on every DS particle (needs Particles/SPH density > 0); "
                      "hydrostatic water: the cheap water model; sph water: SPH water "
                      "particles in a tank (subsection Water). No water effect: no water.");
    prm.declare_entry("Test", "uniaxial compression",
                      Selection("uniaxial compression|three-point bending|uniaxial tension|none"),
                      "The virtual lab test this case runs (paper §3.2, §3.3); uniaxial "
                      "tension: a direct tension test between two grips (not in the paper: "
                      "the in-plane tensile strength that a wedge's splitting loads); none: "
                      "a free scene (ice block and/or water) run to Time/End time.");
    prm.declare_entry("Threads", "0", Integer(0),
                      "OpenMP threads (0: OMP_NUM_THREADS or all cores).");
    prm.leave_subsection();

    prm.enter_subsection("Coupling");
    prm.declare_entry("Substeps", "1", Integer(1),
                      "k: particle steps per structure step (DESIGN.md 'One coupling step'); "
                      "the structure advances with the mean contact force of its k "
                      "substeps. 1 is the single-rate reference.");
    prm.declare_entry("Moment point", "0, 0, 0", List(Double(), 3, 3),
                      "Point about which the ice-load moment of every contact group is "
                      "recorded (m).");
    prm.declare_entry("Ice load CSV", "false", Bool(),
                      "Also write the ice load (time, and per contact group Fx, Fy, Fz in N "
                      "and Mx, My, Mz in N m) to ice_load.csv, one row per series row.");
    prm.leave_subsection();
    structure::declare_parameters(prm); // subsection Structure (effect structure)

    prm.enter_subsection("Ice");
    prm.declare_entry("Thickness", "0", Double(0),
                      "Test = none: thickness h of the level-ice sheet (m), surface to "
                      "surface. The sheet gets the whole number of HCP layers n closest to "
                      "h = (n - 1) D sqrt(2/3) + D (Specimen/Size z is replaced by the "
                      "centre span (n - 1) D sqrt(2/3)); also the L of the calibration and "
                      "the h of the ISO 19906 reference. 0: Specimen/Size as given.");
    prm.declare_entry("Compressive modulus", "1e9", Double(0),
                      "E_c of the ice (Pa): the calibration's target.");
    prm.declare_entry("Compressive strength", "2.3e6", Double(0),
                      "sigma_c of the ice (Pa): the calibration's target.");
    prm.declare_entry("Flexural strength", "0.6e6", Double(0),
                      "sigma_b = sigma_f of the ice (Pa): the calibration's target and "
                      "the flexural strength of the ISO 19906 cone loads.");
    prm.declare_entry("Moment contribution", "0", Double(0, 1),
                      "Calibration = floe: the bonds' beta (Bonds/Moment contribution) the "
                      "lab iterates at. 0 (floe's default) reaches the widest sigma_c/sigma_b; "
                      "a larger beta gives stronger bonds in tension for the same sigma_b "
                      "(docs/calibration.md, docs/validation.md).");
    prm.declare_entry("Bending section", "lab", Selection("lab|sheet"),
                      "Calibration = floe: the section of the bending specimen the lab "
                      "iterates on. lab: the paper's h x h section, the sphere centres "
                      "filling the box and the stress on that box. sheet: the sheet's own "
                      "HCP layers, 19 rows wide, the stress on the ice's section (19 row "
                      "spacings by h), so that the sheet carries its Flexural strength in "
                      "bending; calibrated on the lab section a sheet of 3 layers carries "
                      "16-22% less (docs/calibration.md, 'What the calibrated sheet "
                      "carries'). The compression specimen is the paper's in both.");
    prm.declare_entry("Calibration", "none", Selection("none|paper|floe-fit|floe"),
                      "Where the particle parameters come from. none: Particles and Bonds "
                      "as written. paper: eqs 27-32 (LS-DYNA's particles). floe-fit: floe's "
                      "fitted formulas. floe: floe's virtual lab iterated to the targets "
                      "(cached; docs/calibration.md). Not none: Particles/Young's modulus "
                      "and the Bonds entries are replaced by the calibration for this "
                      "Compressive modulus, strengths, Thickness (as L) and Specimen/"
                      "Particle diameter, and the run prints what it used.");
    prm.leave_subsection();

    prm.enter_subsection("Field reference");
    prm.declare_entry("Measured maximum load", "0", Double(0),
                      "Measured maximum global horizontal ice load (N) the run is compared "
                      "with (paper §5: JZ20-2 175.8 kN); 0: none.");
    prm.declare_entry("Measured period", "0", Double(0),
                      "Measured ice-load period (s) (paper §5: JZ20-2 2.43 s); 0: none.");
    prm.declare_entry("ISO 19906", "none", Selection("none|cone|vertical"),
                      "ISO 19906 reference printed beside the run's load: cone (Croasdale "
                      "and Ralston, with the breaking-length load period) or vertical "
                      "(global crushing p_G h w); docs/iso.md. Uses Ice/Thickness, "
                      "Ice/Flexural strength, Ice/Compressive modulus, Walls/Friction and "
                      "the pusher speed.");
    prm.declare_entry("Waterline diameter", "0", Double(0),
                      "Structure width w at the waterline (m).");
    prm.declare_entry("Top diameter", "0", Double(0),
                      "Cone: neck diameter w_T at the top of the slope (m).");
    prm.declare_entry("Cone angle", "60", Double(0, 90),
                      "Cone: slope from the horizontal (degrees).");
    prm.declare_entry("Crushing coefficient", "2.8e6", Double(0),
                      "Vertical: ISO 19906 ice strength coefficient C_R (Pa).");
    prm.declare_entry("Analysis start", "-1", Double(),
                      "Time (s) from which the ice load is analysed (maximum, peaks, "
                      "period); negative: from the first contact.");
    prm.declare_entry("Load record", "sample", Selection("sample|interval mean"),
                      "Which record of the ice load is analysed. sample: the force of "
                      "the step on which each Series interval ends (columns <group>_Fx, "
                      "...); an impact shorter than the interval is caught only when a "
                      "sample falls in it. interval mean: the impulse over each interval "
                      "divided by its length (<group>_Fx_mean, ...), so every impact "
                      "counts with its impulse and the maximum is that of the interval "
                      "means (the moment stays sampled); series.h5 files written before "
                      "floe recorded these columns do not have them.");
    prm.declare_entry("Smoothing window", "0.1", Double(0),
                      "Moving-average window (s) before picking the load peaks; it removes "
                      "single-particle chatter, not the failure cycles.");
    prm.declare_entry("Hold time", "0.05", Double(0),
                      "Window (s) of the held maximum, the largest mean of the ice load over "
                      "any window this long, reported beside the maximum. The maximum can be "
                      "a spike of a few ms (the last ones before a sheet fails: "
                      "docs/validation.md, \"How long the maxima last\"); the held maximum is "
                      "the load the ice holds that long. 0: not reported.");
    prm.declare_entry("Failure event bonds", "20", Integer(1),
                      "The sheet's failure events ahead of the structure (the period "
                      "from the failures): a burst of bond failures ahead of the "
                      "structure's foremost point counts as one failure of the sheet when "
                      "it breaks at least this many bonds (one crack across a 0.52 m strip "
                      "of three layers of 0.1 m spheres breaks about 40).");
    prm.declare_entry("Failure event gap", "0.1", Double(0),
                      "Bond failures ahead of the structure less than this far apart in "
                      "time (s) belong to one failure event.");
    prm.declare_entry("Failure reach", "0", Double(0),
                      "Only bond failures within this distance (m) ahead of the "
                      "structure's foremost point count as the sheet's failures; 0: any "
                      "distance (far breaks count too). A bending failure opens about "
                      "1.11 L_c ahead of the contact.");
    prm.leave_subsection();

    prm.enter_subsection("Specimen");
    prm.declare_entry("Float", "false", Bool(),
                      "Test = none with hydrostatic water: move the ice block vertically to "
                      "its floating equilibrium (submerged cap volumes carry its weight) "
                      "before the run, so that it does not start by falling or rising.");
    prm.declare_entry("Size", "0.2, 0.2, 0.5", List(Double(0), 3, 3),
                      "Box filled with the HCP lattice, x, y, z (m). Uniaxial: a x a x l "
                      "loaded along z. Bending: length (x) x width (y) x height (z).");
    prm.declare_entry("Particle diameter", "0.02", Double(0),
                      "DS particle diameter D (m).");
    prm.declare_entry("Row direction", "x", Selection("x|y"),
                      "Test = none: the horizontal axis along which the close-packed rows of "
                      "each HCP layer run. A bonded HCP lattice cracks most easily along its "
                      "rows: with rows along x (the drift in the field cases) a crack along "
                      "the drift follows a row and one across it must zigzag; y turns the "
                      "layers by 90 degrees. The lab specimens keep rows along x.");
    prm.declare_entry("Lattice", "hcp", Selection("hcp|hcp grains|random"),
                      "hcp, one HCP lattice (rows along Row direction); hcp grains (Test = "
                      "none only), the plan cut into grains of Grain size, each an HCP lattice "
                      "turned about z by its own random angle (particles/hcp_lattice.h), so "
                      "that cracks do not run along one lattice's rows. The grains keep "
                      "HCP's layers; their boundaries hold fewer spheres and bonds (bonded "
                      "across gaps up to 0.15 D). random, a random dense packing of the box "
                      "(particles/random_packing.h): no rows and no boundaries, bonds every "
                      "way; it holds fewer spheres than HCP (Packing fraction) and needs its "
                      "own calibration (its lab specimens are random too).");
    prm.declare_entry("Packing fraction", "0.55", Double(0.05, 0.7),
                      "Lattice = random: solid fraction of the spheres in the box grown by "
                      "D/2 on each face. A 3-layer sheet jams near 0.56 (HCP: 0.69); a "
                      "fraction the box cannot hold stops with an error.");
    prm.declare_entry("Packing seed", "1", Integer(1),
                      "Lattice = random: seed of the random centres.");
    prm.declare_entry("Bond gap", "0.1", Double(0, 0.5),
                      "Lattice = random: pairs whose surfaces are closer than this times D "
                      "are bonded, at their distance as built (0.1 D: about 6.5 bonds per "
                      "sphere at the default fraction).");
    prm.declare_entry("Grain size", "0", Double(0),
                      "Lattice = hcp grains: the spacing of the grains' seeds (m); 0: 13 D.");
    prm.declare_entry("Grain seed", "1", Integer(1),
                      "Lattice = hcp grains: seed of the grains' angles, offsets and shapes.");
    prm.declare_entry("Ice", "true", Bool(),
                      "Test = none: build the bonded HCP ice block (false: water only).");
    prm.declare_entry("Position", "0, 0, 0", List(Double(), 3, 3),
                      "Test = none: lower corner of the ice block (m).");
    prm.declare_entry("Cut-out", "0, 0, 0", List(Double(), 3, 3),
                      "Test = none: x, y, R (m). The ice block leaves out every sphere that "
                      "would reach into the vertical cylinder of radius R about (x, y): a "
                      "sheet whose front already follows a round structure, as level ice "
                      "does once it has broken against it, instead of a straight edge that "
                      "the structure first meets at one point (docs/validation.md, 'A front "
                      "that follows the cone'). Extend Size and Position so that the sheet "
                      "reaches around the structure as far as it should. R = 0: no cut-out.");
    prm.declare_entry("Cusp", "0, 0, 0", List(Double(), 3, 3),
                      "Test = none: x, y, angle (m, m, degrees). The ice block's front is cut "
                      "to a cusp: it keeps only the spheres that lie wholly behind two vertical "
                      "planes through the apex (x, y), which open backwards from +x, the drift, "
                      "at the interior angle. That is the front a sheet is left with where two "
                      "earlier failures' arcs meet, and the wedge of Nevel's breaking-length "
                      "analysis (tools/wedge_breaking_length.py; docs/validation.md, 'A front "
                      "cut to a cusp'). Angle 0: no cusp; otherwise between 0 and 180 degrees "
                      "(180: a straight front at x). Not together with Cut-out.");
    prm.declare_entry("Cusp spacing", "0", Double(0),
                      "Test = none, with a Cusp: the front is a row of equal cusps, their "
                      "apexes this far apart across the drift (m) at y + k * spacing, every "
                      "sphere cut by the faces of the cusp whose apex is nearest to it across "
                      "the drift: a zigzag front whose valleys lie (spacing/2)/tan(angle/2) "
                      "behind the apexes. 0: one cusp, its faces running through the block.");
    prm.leave_subsection();

    prm.enter_subsection("Particles");
    prm.declare_entry("DEM density", "900", Double(0),
                      "Density of the DEM sphere rho_DEM (kg/m^3); paper §3.2: 900, "
                      "800 with an SPH part.");
    prm.declare_entry("SPH density", "0", Double(0),
                      "Density of the SPH part of each DS particle rho_SPH (kg/m^3); "
                      "m_SPH = rho_SPH pi D^3/6 joins the nodal mass. 0: DEM only.");
    prm.declare_entry("Young's modulus", "1.2e9", Double(0),
                      "Particle elastic modulus E of the DES law (Pa), eq 10.");
    prm.declare_entry("Poisson's ratio", "0.3", Double(0, 0.4999),
                      "Particle Poisson's ratio nu of the DES law, eq 10.");
    prm.declare_entry("Normal stiffness coefficient", "0.01", Double(0),
                      "N_k of eq 10 (Table 1: 0.01).");
    prm.declare_entry("Tangential to normal stiffness ratio", "0.29", Double(0),
                      "S_k/N_k = k_t/k_n (Table 1: 0.29).");
    prm.declare_entry("Normal damping", "0.7", Double(0, 1),
                      "C_n, fraction of critical damping of a contact (Table 1: 0.7).");
    prm.declare_entry("Tangential damping", "0.4", Double(0, 1),
                      "C_s, fraction of critical tangential damping (Table 1: 0.4).");
    prm.declare_entry("Friction", "0.3", Double(0),
                      "Interparticle (internal) friction coefficient mu_b (Table 1: 0.3).");
    prm.leave_subsection();

    prm.enter_subsection("Bonds");
    prm.declare_entry("Bond modulus", "755e6", Double(0),
                      "Cementation modulus b_c (Pa); p_n = (pi r/2) p_r^2 b_c, eq 15.");
    prm.declare_entry("Stiffness ratio", "0.3", Double(0),
                      "z = p_s/p_n, eq 16 (dimensionless).");
    prm.declare_entry("Normal strength", "0.94e6", Double(0),
                      "Tensile bond strength b_n (Pa).");
    prm.declare_entry("Shear strength", "0.94e6", Double(0),
                      "Shear bond strength b_s (Pa).");
    prm.declare_entry("Radius coefficient", "1.0", Double(0),
                      "Bond radius coefficient p_r: bond radius R = p_r r.");
    prm.declare_entry("Failure criterion", "tension-shear",
                      Selection("tension-shear|mohr-coulomb"),
                      "tension-shear: break when sigma > b_n or tau > b_s. mohr-coulomb: "
                      "the shear strength grows by sigma_c tan(phi) under compression.");
    prm.declare_entry("Friction angle", "0", Double(0, 89),
                      "Mohr-Coulomb friction angle phi (degrees).");
    prm.declare_entry("Moment contribution", "1.0", Double(0, 1),
                      "beta (dimensionless, 0..1): share of the bond's bending and "
                      "twisting moments in its failure stresses, sigma = F_n/A + "
                      "beta |M_b| R/I, tau = |F_s|/A + beta |M_t| R/J (Potyondy's "
                      "moment-contribution factor). The moments act on the particles "
                      "in full whatever beta is.");
    prm.declare_entry("Normal damping ratio", "0", Double(0, 1),
                      "Dashpot in parallel with the bond's normal and bending springs, "
                      "as a fraction of their critical damping on the pair's effective "
                      "mass and moment of inertia, c = 2 zeta sqrt(m_eff k). It takes the "
                      "lattice's vibration (the waves a failing bond releases) and never "
                      "breaks a bond. 0: undamped bonds (the lab calibration's).");
    prm.declare_entry("Tangential damping ratio", "0", Double(0, 1),
                      "The same for the bond's shear and twisting springs.");
    prm.leave_subsection();

    prm.enter_subsection("Walls");
    prm.declare_entry("Stiffness factor", "152.38", Double(0),
                      "f_s of eq 9: wall stiffness = f_s k_n (paper: 152.38).");
    prm.declare_entry("Friction", "0.014", Double(0),
                      "Friction coefficient mu between particles and walls (lab: 0.014).");
    prm.declare_entry("Water stiffness factor", "5", Double(0),
                      "f_w: the analytic walls keep SPH water particles out with a normal "
                      "penalty of stiffness f_w m c^2/dx^2 inside half a spacing dx of the wall "
                      "(m: particle mass, c: SPH sound speed; f_w = 1 is the stiffness of a water "
                      "layer one spacing thick), beside the semi-analytical wall pressure "
                      "(contact/walls.h, docs/sph.md). Water slides on the walls without "
                      "friction. Stable for 0.25 sqrt(f_w) h/dx < 2 (the CFL step); 5: the "
                      "value that holds a water column longest.");
    prm.leave_subsection();

    prm.enter_subsection("Loading");
    prm.declare_entry("Pusher velocity", "0, 0, 0", List(Double(), 3, 3),
                      "Test = none: the ice velocity (m/s) at which Driver drives the sheet "
                      "by its far edge (its lowest coordinate along this velocity), the rest "
                      "of the sheet free; 0, 0, 0: no driver.");
    prm.declare_entry("Pusher ramp time", "0", Double(0),
                      "The driver's speed rises linearly from 0 to Pusher velocity over this "
                      "time (s), so that the sheet is not started by an impact; 0: at once.");
    prm.declare_entry("Driver", "pusher", Selection("pusher|band"),
                      "How the sheet's far edge is driven at Pusher velocity. pusher: a plane "
                      "wall touching the last spheres (effect 'walls'); the edge may lift, "
                      "rotate, open and leave the plane: a finite floe pushed from behind. "
                      "band: the particles within Band depth of the far edge, in strips two "
                      "diameters wide across the drift, get the mean horizontal velocity of "
                      "each strip prescribed (the nodes' relative motion, vertical motion and "
                      "rotation free, so the edge floats, turns and bends): the far field of "
                      "level ice, which moves with the drift and holds the edge together "
                      "laterally.");
    prm.declare_entry("Band depth", "0", Double(0),
                      "Driver = band: the band holds the particles whose coordinate along "
                      "Pusher velocity is within this distance (m) of the far edge; at least "
                      "one particle diameter.");
    prm.declare_entry("Band edges", "far", Selection("far|far and sides"),
                      "Driver = band: which edges of the sheet the band holds. far: the far "
                      "edge only, the lateral edges free (a floe as wide as the sheet). far "
                      "and sides: also the particles within Band depth of the two lateral "
                      "edges, in strips two diameters long along the drift, each given the "
                      "drift as its mean horizontal velocity: level ice as unbounded across "
                      "the drift as along it, whose far field keeps a radial crack from "
                      "opening the sheet into halves that move apart.");
    prm.declare_entry("Rubble clearing", "none", Selection("none|near structure"),
                      "Test = none, a diagnostic and not a model of the ice (docs/validation.md, "
                      "\"Clearing the rubble\"). near structure: every Clearing interval, each "
                      "piece of broken ice (spheres joined by intact bonds) of fewer than "
                      "Clearing piece size spheres that has a sphere within Clearing reach of a "
                      "contact surface of the structure is taken out of the run, as the field's "
                      "ice channel carries the broken ice around a structure: it is moved "
                      "rigidly to a lot beside the sheet and downstream of the structure (along "
                      "the horizontal part of Pusher velocity; +x without one) and held still "
                      "there, and rubble_cleared.csv lists what each search took. "
                      "The sheet and larger floes stay. none: the broken ice stays where it "
                      "is (every run before 2026-12-24).");
    prm.declare_entry("Clearing piece size", "50", Integer(2),
                      "Rubble clearing: a piece of fewer spheres than this is rubble.");
    prm.declare_entry("Clearing reach", "2", Double(0),
                      "Rubble clearing: a piece is cleared when the surface of one of its "
                      "spheres lies within this distance (m) of a contact surface of the "
                      "structure.");
    prm.declare_entry("Clearing interval", "0.05", Double(0),
                      "Rubble clearing: the simulated time (s) between two searches for "
                      "rubble.");
    prm.declare_entry("Speed", "0.01", Double(0),
                      "Speed of the moving plate, indenter or grip (m/s); paper: 10 mm/s.");
    prm.declare_entry("Maximum displacement", "0.01", Double(0),
                      "The run stops when the plate, indenter or grip has moved this far (m).");
    prm.declare_entry("Stop fraction", "0.5", Double(0, 1),
                      "The run stops once bonds have broken and the load has fallen below "
                      "this fraction of its peak (0: run to the maximum displacement).");
    prm.declare_entry("Span", "1.0", Double(0),
                      "Three-point bending: distance between the two supports (m).");
    prm.declare_entry("Roller radius", "0.02", Double(0),
                      "Three-point bending: radius of the support cylinders (m).");
    prm.declare_entry("Indenter radius", "0.02", Double(0),
                      "Three-point bending: radius of the loading cylinder (m).");
    prm.declare_entry("Tension axis", "x", Selection("x|y|z"),
                      "Uniaxial tension: the axis the specimen is pulled along. The HCP "
                      "layers are normal to z and their close-packed rows run along x, as "
                      "in a level-ice sheet with Row direction = x: x pulls along the rows, "
                      "y across them (both in the sheet's plane), z through the layers.");
    prm.declare_entry("Grip depth", "3", Double(0),
                      "Uniaxial tension: each grip holds the particles within this many "
                      "particle diameters of its end of the specimen (at least 0.5, so "
                      "that it holds the end's layer of spheres). The fixed grip's mean "
                      "velocity is held at zero, the moving grip's at Speed along Tension "
                      "axis; within a grip the nodes move freely, so the grip pulls every "
                      "node with the same force per unit mass (a uniform traction, not a "
                      "clamp) and the specimen may narrow there. The load still enters "
                      "near a grip's inner edge, where the specimen breaks first; the "
                      "strength grows by 5.1% from 1.5 to 3 diameters and by 0.5% from 3 to "
                      "6 (cases/lab-tension), so 3 is the default.");
    prm.leave_subsection();

    prm.enter_subsection("SPH");
    prm.declare_entry("Kernel", "cubic spline", Selection("cubic spline|wendland c2"),
                      "Smoothing kernel W (support 2h): cubic B-spline (LS-DYNA, the "
                      "paper) or Wendland C2.");
    prm.declare_entry("Smoothing length factor", "1.2", Double(0.5, 3),
                      "h / particle spacing (D for DS parts, the water spacing for "
                      "water); LS-DYNA's default 1.2.");
    prm.declare_entry("Density", "continuity", Selection("continuity|summation"),
                      "Density by the continuity equation (the paper's) or by "
                      "summation rho_i = sum m_j W_ij.");
    prm.declare_entry("Equation of state", "gruneisen", Selection("gruneisen|tait"),
                      "gruneisen: p = rho0 c^2 (rho/rho0 - 1) (the paper's NULL + "
                      "GRUNEISEN); tait: p = rho0 c^2/gamma ((rho/rho0)^gamma - 1).");
    prm.declare_entry("Sound speed", "1650", Double(0),
                      "c (m/s); paper: 1.65e6 mm/s. Free-surface water cases may use "
                      "the numerical 10 sqrt(g H) (density errors below 1%).");
    prm.declare_entry("Tait exponent", "7", Double(1),
                      "gamma of the Tait EOS (-).");
    prm.declare_entry("Cut-off pressure", "2000", Double(0),
                      "P_C (Pa): the pressure never falls below -P_C; paper 2 kPa "
                      "(JZ20-2), 50 kPa (JZ9-3).");
    prm.declare_entry("Artificial stress", "0.2", Double(0, 1),
                      "epsilon of Monaghan's (2000) artificial stress: pairs under tension "
                      "(p < 0) closer than the particle spacing are pushed apart by "
                      "epsilon |p| (W(r)/W(dp))^4, which keeps water torn at -P_C from "
                      "clumping into pairs (docs/sph.md). Water and boundary particles "
                      "only: the DS parts of the ice keep the paper's model. 0 turns it off.");
    prm.declare_entry("Density diffusion", "0.1", Double(0, 1),
                      "delta of delta-SPH: a diffusion of the continuity density between "
                      "water particles (Molteni & Colagrossi 2009) without its hydrostatic "
                      "part (Fourtakas et al. 2019), which damps the pressure noise of "
                      "water at rest and at interfaces (docs/sph.md; a DS ice block floats "
                      "13.6% high without it). 0 turns it off. Its work is booked as "
                      "dissipated.");
    prm.declare_entry("Viscosity alpha", "0.1", Double(0),
                      "Monaghan artificial viscosity, linear coefficient alpha (-).");
    prm.declare_entry("Viscosity beta", "0", Double(0),
                      "Monaghan artificial viscosity, quadratic coefficient beta (-).");
    prm.leave_subsection();

    prm.enter_subsection("Water");
    prm.declare_entry("Density", "1025", Double(0),
                      "Water density rho_w (kg/m^3); sea water 1025.");
    prm.declare_entry("Level", "0", Double(),
                      "Still-water level z_w (m): the hydrostatic model's surface, and "
                      "the surface of the SPH water's initial hydrostatic pressure.");
    prm.declare_entry("Current", "0, 0, 0", List(Double(), 3, 3),
                      "Hydrostatic model: current velocity u (m/s).");
    prm.declare_entry("Linear drag", "0", Double(0),
                      "Hydrostatic model: c_lin (1/s), force -rho_w V_sub c_lin (v - u).");
    prm.declare_entry("Drag coefficient", "0", Double(0),
                      "Hydrostatic model: C_d (-), force -1/2 rho_w C_d A_sub |v-u|(v-u).");
    prm.declare_entry("Added mass coefficient", "0", Double(0),
                      "Hydrostatic model: C_a (-), added mass C_a rho_w V_sub (0.5: sphere).");
    prm.declare_entry("Plate added mass", "false", Bool(),
                      "Hydrostatic model: the inertia of the deep water under a floating "
                      "sheet (linear potential flow, rigid lid): the vertical motion of "
                      "the sheet's columns, on a grid of square cells, sets the water in "
                      "motion with the added mass rho_w/k per unit area of a deflection of "
                      "wavenumber k (particles/plate_added_mass.h). Vertical only; not "
                      "with Added mass coefficient > 0.");
    prm.declare_entry("Added mass cell size", "0", Double(0),
                      "Plate added mass: side s of the grid's square cells (m); 0: four "
                      "particle diameters. Deflections shorter than two cells get no "
                      "added mass.");
    prm.declare_entry("Added mass margin", "1", Double(0),
                      "Plate added mass: room the grid leaves on every side of the sheet's "
                      "plan (m), beyond one cell and the drift over the run (driver "
                      "velocity x End time). A sheet pushed against a structure also "
                      "spreads sideways; ice that leaves the grid carries no added mass, "
                      "and the run warns when it first does.");
    prm.declare_entry("Added mass solver", "dense", Selection("dense|fft"),
                      "Plate added mass: how its implicit system is solved, to the same "
                      "tolerance either way. dense: the system's cells' dense matrix, "
                      "conjugate gradients preconditioned by an earlier step's factor "
                      "(n^2 per product, n^3 per factor, 8 n^2 bytes for n cells; the "
                      "runs before 2026-12-22). fft: matrix-free products by FFT on the "
                      "grid and a circulant preconditioner (N log N for the grid's N "
                      "cells): the choice for cells finer than 4 D (docs/performance.md, "
                      "\"Plate added mass\").");
    prm.declare_entry("Added mass depth", "0", Double(0),
                      "Plate added mass: the depth d of the lid (m). Ice whose centre is "
                      "more than d below the level (broken pieces pushed under the sheet, "
                      "rubble at the toe) is not the lid: its share of the added mass falls "
                      "linearly to none at 2 d. 0: every node touching the water.");
    prm.declare_entry("Particle spacing", "0", Double(0),
                      "SPH water: lattice spacing dx (m), mass rho_w dx^3; 0: the "
                      "particle diameter.");
    prm.declare_entry("Block lower", "0, 0, 0", List(Double(), 3, 3),
                      "SPH water: lower corner of the water volume (m).");
    prm.declare_entry("Block upper", "0, 0, 0", List(Double(), 3, 3),
                      "SPH water: upper corner of the water volume (m).");
    prm.declare_entry("Tank lower", "0, 0, 0", List(Double(), 3, 3),
                      "SPH water: inner lower corner of the open-topped tank (m).");
    prm.declare_entry("Tank upper", "0, 0, 0", List(Double(), 3, 3),
                      "SPH water: inner upper corner of the tank (m); its walls rise to "
                      "this height.");
    prm.declare_entry("Boundary layers", "3", Integer(1),
                      "SPH water: layers of dynamic boundary particles (>= 2h/dx).");
    prm.leave_subsection();

    prm.enter_subsection("Time");
    prm.declare_entry("End time", "1", Double(0),
                      "Test = none: simulated time to run (s).");
    prm.declare_entry("Time step", "0", Double(0),
                      "Particle time step (s). 0: safety factor x the critical step. A "
                      "value above the critical step is refused.");
    prm.declare_entry("Safety factor", "0.8", Double(0, 1),
                      "Fraction of the critical time step used when Time step = 0 "
                      "(docs/theory.md: 0.5 and 0.8 give the same lab results to 0.003%).");
    prm.declare_entry("Skin", "0.1", Double(0, 2),
                      "Verlet skin of the neighbour list as a fraction of D.");
    prm.declare_entry("Adaptive SPH step", "false", Bool(),
                      "With SPH: check the CFL step 0.25 h/(c + v_max) against the current "
                      "SPH speeds every step and halve the time step (down from the "
                      "start-up one, which assumes a speed) while it is above it; it "
                      "doubles back once it fits twice over with 20% to spare. Changes "
                      "only between structure steps; the structure's step follows.");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Directory", "output", dealii::Patterns::Anything(),
                      "Folder for every output file (created if needed), relative to "
                      "the current directory.");
    prm.declare_entry("Series interval", "2e-4", Double(0),
                      "Simulated time between rows of the HDF5 time series (s).");
    prm.declare_entry("Snapshot interval", "0", Double(0),
                      "Simulated time between ParaView particle snapshots (s); 0: only "
                      "the first and the last.");
    prm.declare_entry("Progress", "true", Bool(),
                      "Print a progress line (simulated time, steps/s, ETA).");
    prm.leave_subsection();

    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Interval", "0", Double(0),
                      "Simulated time between checkpoints of the whole state of the run "
                      "(s); 0: none. floe run CASE --restart continues from the last one "
                      "bit for bit (docs/reliability.md, 'Checkpoint and restart').");
    prm.declare_entry("File", "checkpoint.h5", dealii::Patterns::Anything(),
                      "The checkpoint (HDF5), relative to Output/Directory unless absolute. "
                      "Each one is written to a temporary file, synced and renamed over "
                      "the last; the one before is kept as <name>.prev.h5.");
    prm.leave_subsection();
  }

  particles::DesContactLaw CaseParameters::particle_law() const
  {
    return particles::DesContactLaw(particle_contact);
  }

  contact::WaterWallLaw CaseParameters::water_wall_law() const
  {
    contact::WaterWallLaw w;
    w.stiffness_factor = water_wall_stiffness;
    w.spacing          = water_spacing > 0 ? water_spacing : diameter; // as Simulation::build_water
    w.gravity          = has("gravity") ? particles::Vec3(0, 0, -9.81) : particles::Vec3::Zero();
    return w;
  }

  particles::DesContactLaw CaseParameters::wall_law() const
  {
    particles::DesContactParameters w = particle_contact;
    w.stiffness_scale = wall_stiffness_factor;
    w.friction        = wall_friction;
    return particles::DesContactLaw(w);
  }

  double CaseParameters::sph_mass() const
  {
    return sph_density * M_PI * diameter * diameter * diameter / 6.0;
  }

  namespace
  {
    std::array<double, 3> read_vector(ParameterHandler &prm, const std::string &entry)
    {
      const auto v = dealii::Utilities::split_string_list(prm.get(entry));
      std::array<double, 3> a{{0, 0, 0}};
      for (int d = 0; d < 3; ++d)
        a[d] = dealii::Utilities::string_to_double(v[d]);
      return a;
    }

    /// The path itself or its nearest ancestor that exists; empty if none
    /// does (a relative path whose first component is new).
    std::filesystem::path nearest_existing(std::filesystem::path p)
    {
      std::error_code ec;
      while (!p.empty() && !std::filesystem::exists(p, ec) && p != p.parent_path())
        p = p.parent_path();
      return p;
    }

    void require(bool ok, const CaseParameters &c, const std::string &entry,
                 const std::string &message)
    {
      if (!ok)
        throw InputError(c.file, entry, message);
    }
  } // namespace

  namespace
  {
    /// Entries floe declared after its checkpoints' fingerprint took its
    /// present form (2026-12-21), each with the value at which it repeats
    /// what floe did before it. At that value an entry is left out of the
    /// fingerprint, so that a checkpoint written by an older floe restarts
    /// on this one; at any other value it is in it. A new entry that does
    /// not change the motion at its default goes here.
    struct EntryAddedSince
    {
      const char *section, *name;
      const char *unchanged; ///< a number (compared as one: "1" is "1.0") or a word
    };
    constexpr EntryAddedSince entries_added_since_the_fingerprint[] = {
      {"Water", "Added mass margin", "1"},
      {"Water", "Added mass solver", "dense"},
      {"Specimen", "Cusp", "0, 0, 0"},
      {"Specimen", "Cusp spacing", "0"},
      {"Loading", "Rubble clearing", "none"},
      {"Loading", "Clearing piece size", "50"},
      {"Loading", "Clearing reach", "2"},
      {"Loading", "Clearing interval", "0.05"},
    };

    /// ShortPRM text of a section's lines "set <name> = <value>": deal.II
    /// pads each name to the longest of its section. Without the entries
    /// above at their unchanged values, laid out as deal.II lays out the
    /// section without them (only a section that lost an entry is laid out
    /// again; every other line is kept as it was).
    std::string without_entries_added_since(const std::string &text)
    {
      struct Entry
      {
        std::string line, indent, name, rest; ///< as printed; rest: from the '=' on
      };
      std::istringstream       in(text);
      std::ostringstream       out;
      std::vector<std::string> sections;
      std::vector<Entry>       block; // the current section's "set" lines
      bool                     dropped = false;
      const auto flush = [&]() {
        if (dropped)
          {
            std::size_t width = 0;
            for (const Entry &e : block)
              width = std::max(width, e.name.size());
            for (const Entry &e : block)
              out << e.indent << "set " << e.name << std::string(width - e.name.size(), ' ') << ' '
                  << e.rest << '\n';
          }
        else
          for (const Entry &e : block)
            out << e.line << '\n';
        block.clear(), dropped = false;
      };
      const auto unchanged = [&](const std::string &name, const std::string &value) {
        for (const EntryAddedSince &a : entries_added_since_the_fingerprint)
          if (sections.size() == 1 && sections[0] == a.section && name == a.name)
            {
              if (value == a.unchanged)
                return true;
              try
                {
                  std::size_t used = 0;
                  const double v = std::stod(value, &used);
                  return used == value.size() && v == std::stod(a.unchanged);
                }
              catch (const std::exception &)
                {
                  return false;
                }
            }
        return false;
      };
      for (std::string line; std::getline(in, line);)
        {
          const std::size_t first = line.find_first_not_of(' ');
          const std::string body  = first == std::string::npos ? "" : line.substr(first);
          const std::size_t eq    = body.find('=');
          if (body.rfind("set ", 0) == 0 && eq != std::string::npos)
            {
              Entry e{line, line.substr(0, first), body.substr(4, eq - 4), body.substr(eq)};
              e.name.erase(e.name.find_last_not_of(' ') + 1);
              const std::size_t v = e.rest.find_first_not_of("= ");
              if (unchanged(e.name, v == std::string::npos ? "" : e.rest.substr(v)))
                {
                  dropped = true;
                  continue;
                }
              block.push_back(e);
              continue;
            }
          flush();
          if (body.rfind("subsection ", 0) == 0)
            sections.push_back(body.substr(11));
          else if (body == "end" && !sections.empty())
            sections.pop_back();
          out << line << '\n';
        }
      flush();
      std::string result = out.str();
      if (!text.empty() && text.back() != '\n' && !result.empty())
        result.pop_back(); // getline dropped no newline at the end
      return result;
    }

    /// FNV-1a, 64 bits, of prm's values with the entries that do not change
    /// the motion set to fixed values first: the checkpoint settings, the
    /// thread count (the motion is bit-identical across thread counts,
    /// docs/reliability.md), the progress line and, with with_end_time
    /// false, Time/End time (a longer run is the shorter one carried on).
    std::string fingerprint(dealii::ParameterHandler &prm, bool with_end_time)
    {
      prm.enter_subsection("Checkpoint");
      prm.set("Interval", "0");
      prm.set("File", "checkpoint.h5");
      prm.leave_subsection();
      prm.enter_subsection("Scene");
      prm.set("Threads", "0");
      prm.leave_subsection();
      prm.enter_subsection("Output");
      prm.set("Progress", "true");
      prm.leave_subsection();
      if (!with_end_time)
        {
          prm.enter_subsection("Time");
          prm.set("End time", "1");
          prm.leave_subsection();
        }
      std::ostringstream text;
      prm.print_parameters(text, ParameterHandler::ShortPRM);
      return fnv1a_hex(without_entries_added_since(text.str()), fnv1a_standard_basis);
    }
  } // namespace

  std::string parameter_hash(dealii::ParameterHandler &prm) { return fingerprint(prm, false); }

  std::string parameter_hash_with_end_time(dealii::ParameterHandler &prm)
  {
    return fingerprint(prm, true);
  }

  CaseParameters read_case(const std::string &file,
                           const std::vector<std::pair<std::string, std::string>> &overrides)
  {
    ParameterHandler prm;
    declare_parameters(prm);
    read_parameter_file(prm, file, overrides);

    CaseParameters c;
    c.file = file;
    prm.enter_subsection("Scene");
    for (const auto &e : dealii::Utilities::split_string_list(prm.get("Effects")))
      c.effects.insert(e);
    c.test    = prm.get("Test") == "uniaxial compression" ? LabTest::uniaxial_compression
              : prm.get("Test") == "uniaxial tension"     ? LabTest::uniaxial_tension
              : prm.get("Test") == "none"                 ? LabTest::none
                                                          : LabTest::three_point_bending;
    c.threads = prm.get_integer("Threads");
    prm.leave_subsection();

    prm.enter_subsection("Specimen");
    {
      const auto v = dealii::Utilities::split_string_list(prm.get("Size"));
      for (int d = 0; d < 3; ++d)
        c.size[d] = dealii::Utilities::string_to_double(v[d]);
    }
    c.diameter = prm.get_double("Particle diameter");
    c.ice      = prm.get_bool("Ice");
    c.position = read_vector(prm, "Position");
    c.cut_out  = read_vector(prm, "Cut-out");
    c.cusp     = read_vector(prm, "Cusp");
    c.cusp_spacing = prm.get_double("Cusp spacing");
    c.float_ice = prm.get_bool("Float");
    c.row_direction = prm.get("Row direction");
    c.lattice       = prm.get("Lattice");
    c.grain_size    = prm.get_double("Grain size");
    c.grain_seed    = unsigned(prm.get_integer("Grain seed"));
    c.packing_fraction = prm.get_double("Packing fraction");
    c.packing_seed     = unsigned(prm.get_integer("Packing seed"));
    c.bond_gap         = prm.get_double("Bond gap");
    prm.leave_subsection();

    prm.enter_subsection("Particles");
    c.dem_density                            = prm.get_double("DEM density");
    c.sph_density                            = prm.get_double("SPH density");
    c.particle_contact.youngs_modulus        = prm.get_double("Young's modulus");
    c.particle_contact.poissons_ratio        = prm.get_double("Poisson's ratio");
    c.particle_contact.normal_stiffness_coeff = prm.get_double("Normal stiffness coefficient");
    c.particle_contact.tangential_to_normal  = prm.get_double("Tangential to normal stiffness ratio");
    c.particle_contact.normal_damping        = prm.get_double("Normal damping");
    c.particle_contact.tangential_damping    = prm.get_double("Tangential damping");
    c.particle_contact.friction              = prm.get_double("Friction");
    prm.leave_subsection();

    prm.enter_subsection("Bonds");
    c.bond.bond_modulus       = prm.get_double("Bond modulus");
    c.bond.stiffness_ratio    = prm.get_double("Stiffness ratio");
    c.bond.normal_strength    = prm.get_double("Normal strength");
    c.bond.shear_strength     = prm.get_double("Shear strength");
    c.bond.radius_coefficient = prm.get_double("Radius coefficient");
    c.bond.criterion = prm.get("Failure criterion") == "mohr-coulomb"
                         ? particles::BondFailureCriterion::mohr_coulomb
                         : particles::BondFailureCriterion::tension_shear;
    c.bond.friction_angle = prm.get_double("Friction angle") * M_PI / 180.0;
    c.bond.moment_contribution = prm.get_double("Moment contribution");
    c.bond.normal_damping_ratio     = prm.get_double("Normal damping ratio");
    c.bond.tangential_damping_ratio = prm.get_double("Tangential damping ratio");
    prm.leave_subsection();

    prm.enter_subsection("Walls");
    c.wall_stiffness_factor = prm.get_double("Stiffness factor");
    c.wall_friction         = prm.get_double("Friction");
    c.water_wall_stiffness  = prm.get_double("Water stiffness factor");
    prm.leave_subsection();

    prm.enter_subsection("Loading");
    c.loading_speed    = prm.get_double("Speed");
    c.pusher_velocity  = read_vector(prm, "Pusher velocity");
    c.pusher_ramp_time = prm.get_double("Pusher ramp time");
    c.driver           = prm.get("Driver");
    c.band_depth       = prm.get_double("Band depth");
    c.band_edges       = prm.get("Band edges");
    c.max_displacement = prm.get_double("Maximum displacement");
    c.stop_fraction    = prm.get_double("Stop fraction");
    c.span             = prm.get_double("Span");
    c.roller_radius    = prm.get_double("Roller radius");
    c.indenter_radius  = prm.get_double("Indenter radius");
    c.tension_axis     = prm.get("Tension axis") == "x" ? 0 : prm.get("Tension axis") == "y" ? 1 : 2;
    c.grip_depth       = prm.get_double("Grip depth");
    c.clearing.on         = prm.get("Rubble clearing") == "near structure";
    c.clearing.piece_size = std::size_t(prm.get_integer("Clearing piece size"));
    c.clearing.reach      = prm.get_double("Clearing reach");
    c.clearing.interval   = prm.get_double("Clearing interval");
    prm.leave_subsection();

    prm.enter_subsection("SPH");
    c.sph.kernel = prm.get("Kernel") == "wendland c2" ? particles::SphKernelType::wendland_c2
                                                      : particles::SphKernelType::cubic_spline;
    c.sph_smoothing_factor = prm.get_double("Smoothing length factor");
    c.sph.density = prm.get("Density") == "summation" ? particles::SphDensityMethod::summation
                                                      : particles::SphDensityMethod::continuity;
    c.sph.eos.type = prm.get("Equation of state") == "tait" ? particles::SphEosType::tait
                                                            : particles::SphEosType::gruneisen;
    c.sph.eos.sound_speed = prm.get_double("Sound speed");
    c.sph.eos.gamma       = prm.get_double("Tait exponent");
    c.sph.eos.cutoff      = prm.get_double("Cut-off pressure");
    c.sph.alpha           = prm.get_double("Viscosity alpha");
    c.sph.artificial_stress = prm.get_double("Artificial stress");
    c.sph.beta            = prm.get_double("Viscosity beta");
    c.sph.density_diffusion = prm.get_double("Density diffusion");
    prm.leave_subsection();

    prm.enter_subsection("Water");
    c.water.density  = prm.get_double("Density");
    c.water.level    = prm.get_double("Level");
    {
      const auto u    = read_vector(prm, "Current");
      c.water.current = particles::Vec3(u[0], u[1], u[2]);
    }
    c.water.linear_drag      = prm.get_double("Linear drag");
    c.water.drag_coefficient = prm.get_double("Drag coefficient");
    c.water.added_mass       = prm.get_double("Added mass coefficient");
    c.plate_added_mass       = prm.get_bool("Plate added mass");
    c.added_mass_cell        = prm.get_double("Added mass cell size");
    c.added_mass_depth       = prm.get_double("Added mass depth");
    c.added_mass_margin      = prm.get_double("Added mass margin");
    c.added_mass_solver      = prm.get("Added mass solver");
    c.water_spacing = prm.get_double("Particle spacing");
    c.water_lower   = read_vector(prm, "Block lower");
    c.water_upper   = read_vector(prm, "Block upper");
    c.tank_lower    = read_vector(prm, "Tank lower");
    c.tank_upper    = read_vector(prm, "Tank upper");
    c.tank_layers   = prm.get_integer("Boundary layers");
    prm.leave_subsection();

    prm.enter_subsection("Time");
    c.end_time      = prm.get_double("End time");
    c.time_step     = prm.get_double("Time step");
    c.safety_factor = prm.get_double("Safety factor");
    c.adaptive_sph_step = prm.get_bool("Adaptive SPH step");
    c.skin_fraction = prm.get_double("Skin");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    c.output_directory  = prm.get("Directory");
    c.series_interval   = prm.get_double("Series interval");
    c.snapshot_interval = prm.get_double("Snapshot interval");
    c.progress          = prm.get_bool("Progress");
    prm.leave_subsection();

    prm.enter_subsection("Checkpoint");
    c.checkpoint_interval = prm.get_double("Interval");
    {
      const std::string f = prm.get("File");
      c.checkpoint_file   = f.empty() || f[0] == '/' ? f : c.output_directory + "/" + f;
    }
    prm.leave_subsection();
    require(!c.checkpoint_file.empty(), c, "Checkpoint/File", "must not be empty");
    // The fingerprint with the End time first: parameter_hash sets it to a fixed value.
    c.parameter_hash_with_end_time = parameter_hash_with_end_time(prm);
    c.parameter_hash               = parameter_hash(prm);

    // Values the patterns cannot check.
    require(c.diameter > 0, c, "Specimen/Particle diameter", "must be positive");
    require(c.dem_density > 0, c, "Particles/DEM density", "must be positive (kg/m^3)");
    require(c.particle_contact.youngs_modulus > 0, c, "Particles/Young's modulus",
            "must be positive (Pa)");
    require(c.particle_contact.normal_stiffness_coeff > 0, c,
            "Particles/Normal stiffness coefficient", "must be positive");
    require(c.particle_contact.tangential_to_normal > 0, c,
            "Particles/Tangential to normal stiffness ratio", "must be positive");
    if (c.has("bonds"))
      {
        require(c.bond.bond_modulus > 0, c, "Bonds/Bond modulus", "must be positive (Pa)");
        require(c.bond.stiffness_ratio > 0, c, "Bonds/Stiffness ratio", "must be positive");
        require(c.bond.normal_strength > 0, c, "Bonds/Normal strength", "must be positive (Pa)");
        require(c.bond.shear_strength > 0, c, "Bonds/Shear strength", "must be positive (Pa)");
        require(c.bond.radius_coefficient > 0, c, "Bonds/Radius coefficient", "must be positive");
      }
    if (c.is_lab() && c.test != LabTest::uniaxial_tension)
      require(c.has("walls"), c, "Scene/Effects",
              "a lab test loads the specimen through walls: add 'walls' to Effects");
    else
      require(c.end_time > 0, c, "Time/End time", "must be positive (s) for Test = none");
    const bool driven = !c.is_lab() && (c.pusher_velocity[0] != 0 || c.pusher_velocity[1] != 0 ||
                                        c.pusher_velocity[2] != 0);
    if (driven && c.driver == "band")
      require(c.band_depth >= c.diameter, c, "Loading/Band depth",
              "Driver = band needs a band at least one particle diameter (" +
                std::to_string(c.diameter) + " m) deep, measured from the sheet's far edge");
    if (driven && c.driver == "pusher")
      require(c.has("walls"), c, "Scene/Effects",
              "Driver = pusher is a wall: add 'walls' to Effects, or set Loading/Driver = band");
    if (c.clearing.on)
      {
        const std::string entry = "Loading/Rubble clearing";
        require(!c.is_lab(), c, entry, "rubble clearing is for a free scene (Scene/Test = none)");
        require(c.has("structure") && c.has("bonds"), c, entry,
                "it clears broken pieces of bonded ice near the structure: add 'bonds' and "
                "'structure' to Scene/Effects, or set it to none");
      }
    require(c.clearing.reach > 0, c, "Loading/Clearing reach", "must be positive (m)");
    require(c.clearing.interval > 0, c, "Loading/Clearing interval", "must be positive (s)");
    if (c.has("sph"))
      require(c.sph_density > 0, c, "Particles/SPH density",
              "the effect 'sph' gives every DS particle an SPH part of this density: set "
              "it above 0 (paper: 100 kg/m^3, with DEM density 800)");
    if (c.has("hydrostatic water") && c.has("sph water"))
      throw InputError(c.file, "Scene/Effects",
                       "choose one water model: 'hydrostatic water' or 'sph water'");
    if (c.has("sph water"))
      {
        require(c.has("gravity"), c, "Scene/Effects",
                "SPH water is initialised hydrostatically: add 'gravity'");
        for (int d = 0; d < 3; ++d)
          {
            require(c.water_upper[d] > c.water_lower[d], c, "Water/Block upper",
                    "every coordinate must exceed Water/Block lower (m)");
            require(c.tank_lower[d] <= c.water_lower[d] && (d == 2 || c.tank_upper[d] >= c.water_upper[d]),
                    c, "Water/Tank lower",
                    "the tank (Tank lower .. Tank upper) must contain the water block");
          }
        require(c.sph.eos.sound_speed > 0, c, "SPH/Sound speed", "must be positive (m/s)");
      }
    prm.enter_subsection("Ice");
    c.ice_thickness = prm.get_double("Thickness");
    c.ice_properties.compressive_modulus = prm.get_double("Compressive modulus");
    c.ice_properties.compressive_strength = prm.get_double("Compressive strength");
    c.ice_properties.flexural_strength = prm.get_double("Flexural strength");
    c.ice_calibration = prm.get("Calibration");
    c.ice_moment_contribution = prm.get_double("Moment contribution");
    c.ice_bending_section     = prm.get("Bending section");
    prm.leave_subsection();
    prm.enter_subsection("Field reference");
    c.field.measured_maximum_load = prm.get_double("Measured maximum load");
    c.field.measured_period = prm.get_double("Measured period");
    c.field.iso = prm.get("ISO 19906");
    c.field.waterline_diameter = prm.get_double("Waterline diameter");
    c.field.top_diameter = prm.get_double("Top diameter");
    c.field.cone_angle = prm.get_double("Cone angle");
    c.field.crushing_coefficient = prm.get_double("Crushing coefficient");
    c.field.analysis_start = prm.get_double("Analysis start");
    c.field.smoothing_window = prm.get_double("Smoothing window");
    c.field.hold_time = prm.get_double("Hold time");
    c.field.load_record = prm.get("Load record");
    c.field.failure_event_bonds = std::size_t(prm.get_integer("Failure event bonds"));
    c.field.failure_event_gap = prm.get_double("Failure event gap");
    c.field.failure_reach = prm.get_double("Failure reach");
    require(c.field.failure_event_gap > 0, c, "Field reference/Failure event gap",
            "must be positive: failures closer than it in time form one event (0.1 s)");
    prm.leave_subsection();
    require(c.cut_out[2] >= 0.0, c, "Specimen/Cut-out", "the radius R must not be negative (m)");
    if (c.cut_out[2] > 0.0)
      require(!c.is_lab(), c, "Specimen/Cut-out",
              "a cut-out is for a free scene's ice block (Scene/Test = none)");
    if (c.cusp[2] != 0.0)
      {
        require(c.cusp[2] > 0.0 && c.cusp[2] <= 180.0, c, "Specimen/Cusp",
                "the cusp's interior angle must lie in (0, 180] degrees (0: no cusp)");
        require(!c.is_lab(), c, "Specimen/Cusp",
                "a cusp is for a free scene's ice block (Scene/Test = none)");
        require(c.cut_out[2] == 0.0, c, "Specimen/Cusp",
                "a front is either cut out (Specimen/Cut-out) or cut to a cusp, not both: "
                "set one of them to 0");
      }
    else
      require(c.cusp_spacing == 0.0, c, "Specimen/Cusp spacing",
              "a row of cusps needs Specimen/Cusp (its first apex and angle); set it, or "
              "leave the spacing at 0");
    if (c.ice_thickness > 0)
      {
        require(!c.is_lab(), c, "Ice/Thickness",
                "a level-ice sheet needs Scene/Test = none (0 keeps the lab specimen's Size)");
        const particles::SheetLayers l = particles::sheet_layers(c.ice_thickness, c.diameter);
        require(l.n >= 1 && l.misfit <= 0.25 * c.diameter * std::sqrt(2.0 / 3.0), c,
                "Ice/Thickness",
                "h = " + std::to_string(c.ice_thickness) + " m is not close to a whole number "
                "of HCP layers of D = " + std::to_string(c.diameter) +
                " m (h = (n - 1) D sqrt(2/3) + D); choose D or h so that it is");
        c.size[2]      = l.centres;
        c.sheet_layers = l.n;
      }
    // After Ice/Thickness, which replaces the height of a sheet.
    for (int d = 0; d < 3; ++d)
      require(c.size[d] >= c.diameter || (d == 2 && c.sheet_layers > 0), c, "Specimen/Size",
              "every side must be at least one particle diameter (" +
                std::to_string(c.diameter) + " m)");
    if (c.field.iso != "none")
      {
        require(c.field.waterline_diameter > 0, c, "Field reference/Waterline diameter",
                "the ISO 19906 reference needs the structure's waterline width (m)");
        require(c.ice_thickness > 0, c, "Ice/Thickness",
                "the ISO 19906 reference needs the ice thickness (m)");
        if (c.field.iso == "cone")
          require(c.field.top_diameter < c.field.waterline_diameter, c,
                  "Field reference/Top diameter", "must be below the waterline diameter (m)");
      }
    if (c.ice_calibration != "none")
      require(c.ice_thickness > 0, c, "Ice/Thickness",
              "the calibration of a sheet needs its thickness (its L)");
    // floe calibrate, the fitted formulas and the paper's set are all for
    // HCP specimens: applied to a random packing they would be wrong.
    require(c.lattice != "random" || c.ice_calibration == "none", c, "Ice/Calibration",
            "Specimen/Lattice = random has no lab calibration (the lab's L = h specimens "
            "are HCP); set Calibration = none and give the Bonds that "
            "tools/calibrate_random_sheet.py CASE prints");
    prm.enter_subsection("Coupling");
    c.coupling_substeps = unsigned(prm.get_integer("Substeps"));
    c.moment_point      = read_vector(prm, "Moment point");
    c.ice_load_csv      = prm.get_bool("Ice load CSV");
    prm.leave_subsection();
    if (c.has("structure"))
      {
        c.structure = structure::parse_parameters(prm, file);
        c.structure.check();
        require(!c.structure.contact_groups.empty(), c, "Structure/Mesh/Contact groups",
                "the particles need at least one contact group of the structure to touch");
      }
    if (c.float_ice)
      require(c.has("hydrostatic water") && !c.is_lab(), c, "Specimen/Float",
              "floating the block needs Test = none and the 'hydrostatic water' effect");
    if (c.has("hydrostatic water"))
      require(c.has("gravity"), c, "Scene/Effects",
              "buoyancy needs gravity: add 'gravity' to Effects");
    if (c.lattice == "hcp grains")
      require(!c.is_lab() && (c.grain_size == 0.0 || c.grain_size >= 2.0 * c.diameter), c,
              "Specimen/Grain size",
              "the grains are for Test = none, and a grain must be at least two particle "
              "diameters across (0: 13 D)");
    if (c.plate_added_mass)
      {
        require(c.has("hydrostatic water") && !c.is_lab() && c.ice, c, "Water/Plate added mass",
                "the plate added mass is the hydrostatic water's: it needs Test = none, an "
                "ice block and the 'hydrostatic water' effect");
        require(c.water.added_mass == 0.0, c, "Water/Added mass coefficient",
                "must be 0 with Plate added mass = true (the plate added mass already "
                "carries the water's vertical inertia)");
      }
    require(c.wall_stiffness_factor > 0, c, "Walls/Stiffness factor", "must be positive");
    {
      // The wall-water oscillation omega = sqrt(f_w) c/dx against the CFL
      // step 0.25 h/c: symplectic Euler needs omega dt < 2.
      const double limit = std::pow(8.0 / c.sph_smoothing_factor, 2);
      std::ostringstream m;
      m << "must be positive and below (8 dx/h)^2 = " << limit
        << " (SPH/Smoothing length factor " << c.sph_smoothing_factor
        << "), or the wall-water penalty is unstable at the CFL step; 5 is the default";
      require(c.water_wall_stiffness > 0 && c.water_wall_stiffness < limit, c,
              "Walls/Water stiffness factor", m.str());
    }
    require(c.loading_speed > 0, c, "Loading/Speed", "must be positive (m/s)");
    require(c.max_displacement > 0, c, "Loading/Maximum displacement", "must be positive (m)");
    require(c.safety_factor > 0, c, "Time/Safety factor", "must be in (0, 1]");
    require(c.series_interval > 0, c, "Output/Series interval", "must be positive (s)");
    require(!c.output_directory.empty(), c, "Output/Directory", "must not be empty");
    // The run creates the directory and its parents; a file in their place
    // would stop it only at its first output, so it is named here.
    if (const auto blocker = nearest_existing(c.output_directory);
        !blocker.empty() && !std::filesystem::is_directory(blocker))
      require(false, c, "Output/Directory",
              "'" + c.output_directory + "' cannot be created: '" + blocker.string() +
                "' exists and is not a directory; move that file or choose another "
                "Output/Directory");
    if (c.test == LabTest::three_point_bending)
      {
        require(c.span < c.size[0], c, "Loading/Span",
                "the supports must lie under the beam: span < Specimen/Size x (" +
                  std::to_string(c.size[0]) + " m)");
        require(c.roller_radius > 0 && c.indenter_radius > 0, c, "Loading/Roller radius",
                "roller and indenter radii must be positive (m)");
      }
    if (c.test == LabTest::uniaxial_tension)
      {
        const double length = c.size[std::size_t(c.tension_axis)];
        require(c.grip_depth >= 0.5, c, "Loading/Grip depth",
                "a grip must hold at least the end's layer of spheres: at least 0.5 "
                "particle diameters");
        require(2.0 * c.grip_depth * c.diameter + 2.0 * c.diameter < length, c,
                "Loading/Grip depth",
                "the two grips (" + std::to_string(c.grip_depth) + " particle diameters "
                  "each) leave less than two diameters of free specimen between them "
                  "along Tension axis (Specimen/Size " + std::to_string(length) +
                  " m): lengthen the specimen or make the grips shallower");
        require(c.has("bonds"), c, "Scene/Effects",
                "a tension test pulls on the bonds: add 'bonds' to Effects");
      }
    return c;
  }

  void print_parameters(std::ostream &out)
  {
    ParameterHandler prm;
    declare_parameters(prm);
    prm.print_parameters(out, ParameterHandler::PRM);
  }
} // namespace floe::simulation
