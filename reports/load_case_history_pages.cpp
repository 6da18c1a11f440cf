#include "reports/load_case_pages.h"

#include "reports/report_pages.h"

namespace forkbench::report {

using namespace plot;

namespace {

struct Panel {
    std::vector<LoadCurve> curves;
    std::string title, yLabel;
};

/// Pens for the n-th curve of a panel: colour first, dashes when the colours repeat.
Pen penFor(std::size_t k) {
    static const Colour colours[] = {Colour::Blue, Colour::Red, Colour::Teal, Colour::Orange, Colour::Purple,
                                     Colour::Green, Colour::Brown};
    return {colours[k % 7], 0.7, 1 + static_cast<int>(k / 7)};
}

/// Curves for channel names (absent ones are left out by the panel).
std::vector<LoadCurve> curves(const TimeHistory& h, const std::vector<std::string>& channels, double scale = 1e-3) {
    std::vector<LoadCurve> out;
    for (std::size_t k = 0; k < channels.size(); ++k) out.push_back({&h, channels[k], channels[k], penFor(k), scale});
    return out;
}

std::vector<std::string> perName(const std::vector<std::string>& names, const std::string& prefix,
                                 const std::string& suffix) {
    std::vector<std::string> out;
    for (const auto& n : names) out.push_back(prefix + n + suffix);
    return out;
}

/// The panels stacked down the page below `top`, each over the whole record.
void drawPanels(PdfDocument& doc, double top, const std::vector<Panel>& panels, const TimeHistory& record) {
    const double begin = record.time_s.front(), end = record.time_s.back();
    const double slot = (top - PageLayout::contentBottom - 4) / static_cast<double>(panels.size());
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const double slotTop = top - slot * static_cast<double>(k);
        const Box box{PageLayout::plotLeft, slotTop - slot + 13, PageLayout::plotRight, slotTop - 9};
        drawLoadPanel(doc, box, panels[k].curves, panels[k].title, panels[k].yLabel, begin, end);
    }
}

}  // namespace

bool hasMastPages(const LoadCaseInputs& in) { return in.names.lift || !in.names.heldCylinders.empty(); }

void drawLoadCaseWheelsPage(PdfDocument& doc, const LoadCaseContext& c) {
    const LoadCaseInputs& in = c.inputs;
    const TimeHistory& loads = *in.run.loads;
    const auto& stations = in.names.stations;
    std::vector<std::string> files{"loads.csv"};
    if (in.motion) files.push_back("motion.csv");
    const double top = drawPageFrame(
        doc, c.footerLine(), c.pageCount, "Wheel loads and the chassis",
        "Hub bushing forces (hub frame) of every wheel station over the record: vertical, longitudinal and their "
        "magnitude. " +
            std::string(in.motion ? "Below: the braking run's speed and deceleration (motion.csv); the front hubs take "
                                    "the braking force and the load the truck pitches onto them."
                                  : "Below: the axle mounts and the rear-axle pivot (chassis frame)."),
        files);
    std::vector<Panel> panels{
        {curves(loads, perName(stations, "hub_", "_Fz")), "hub vertical force, Fz (hub frame)", "force [kN]"},
        {curves(loads, perName(stations, "hub_", "_Fx")), "hub longitudinal force, Fx (hub frame)", "force [kN]"},
        {curves(loads, perName(stations, "hub_", "_Fmag")), "hub force magnitude |F|", "force [kN]"}};
    if (in.motion)
        panels.push_back({curves(*in.motion, {"speed_mps", "deceleration_mps2"}, 1.0), "speed and deceleration",
                          "[m/s], [m/s²]"});
    else
        panels.push_back({curves(loads, {"mount_FL_Fz", "mount_FR_Fz", "mount_RL_Fz", "mount_RR_Fz", "pivot_rear_Fz"}),
                          "axle mounts and rear-axle pivot, Fz (chassis frame)", "force on the chassis [kN]"});
    drawPanels(doc, top, panels, loads);
}

void drawLoadCaseLiftPage(PdfDocument& doc, const LoadCaseContext& c) {
    const LoadCaseInputs& in = c.inputs;
    const TimeHistory& loads = *in.run.loads;
    const double top = drawPageFrame(
        doc, c.footerLine(), c.pageCount, "Mast: the lift",
        "The stage's slide in the mast, the carriage's in the stage and the carriage's lift above its start (the "
        "chains over the stages' sheaves make the carriage move twice the stage, a triplex's three times the middle stage); the lift cylinders' pressure, "
        "their force and the chain tensions (chains only pull: zero is a slack chain); the end stops' buffer forces "
        "and, when the vehicle has it, the guide rollers' friction on each slide.",
        {"loads.csv"});
    drawPanels(doc, top,
               {{curves(loads, {"carriage_lift_m", "middle_slide_m", "stage_slide_m", "carriage_slide_m"}, 1.0), "lift and slides",
                 "position [m]"},
                {curves(loads, perName(in.names.liftCylinders, "", "_p"), 1e-6), "lift cylinder pressure",
                 "pressure [MPa]"},
                {curves(loads, [&] {
                     auto names = perName(in.names.liftCylinders, "", "_F");
                     for (const auto& chain : perName(in.names.chains, "", "_T")) names.push_back(chain);
                     return names;
                 }()),
                 "lift cylinder forces and chain tensions", "force [kN]"},
                {curves(loads, {"middle_stop_F", "stage_stop_F", "carriage_stop_F", "middle_friction_F", "stage_friction_F",
                                "carriage_friction_F"}),
                 "end stops and the rollers' friction (along each slide)", "force [kN]"}},
               loads);
}

void drawLoadCaseMastPage(PdfDocument& doc, const LoadCaseContext& c) {
    const LoadCaseInputs& in = c.inputs;
    const TimeHistory& loads = *in.run.loads;
    const double top = drawPageFrame(
        doc, c.footerLine(), c.pageCount, "Mast: chassis interface, forks, tilt cylinders and rollers",
        "The mast's load on the chassis (its pivot pins, or the weld of a rigid mast; chassis frame), the forks' "
        "(with the payload) on the carriage (carriage frame), the tilt "
        "cylinders' forces, and the roller loads across each slide (fore-aft Fx and lateral Fy, each slide's "
        "reaction shared by its two roller pairs at their current heights).",
        {"loads.csv"});
    auto interface = curves(loads, {"mast_Fx", "mast_Fz", "forks_Fx", "forks_Fz"});
    for (auto& curve : curves(loads, perName(in.names.heldCylinders, "", "_F"))) {
        curve.pen = penFor(interface.size());
        interface.push_back(curve);
    }
    drawPanels(doc, top,
               {{interface, "mast on the chassis, forks on the carriage, tilt cylinders", "force [kN]"},
                {curves(loads, {"mast_My", "forks_My"}), "pitch moments My: the mast on the chassis, the forks on the carriage",
                 "moment [kN m]"},
                {curves(loads, {"middle_rollers_lower_Fx", "middle_rollers_upper_Fx", "stage_rollers_lower_Fx",
                                "stage_rollers_upper_Fx", "carriage_rollers_lower_Fx", "carriage_rollers_upper_Fx"}),
                 "roller loads, fore-aft", "force [kN]"},
                {curves(loads, {"middle_rollers_lower_Fy", "middle_rollers_upper_Fy", "stage_rollers_lower_Fy",
                                "stage_rollers_upper_Fy", "carriage_rollers_lower_Fy", "carriage_rollers_upper_Fy"}),
                 "roller loads, lateral", "force [kN]"}},
               loads);
}

}  // namespace forkbench::report
