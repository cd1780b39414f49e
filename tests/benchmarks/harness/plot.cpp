#include "plot.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <iostream>

namespace planner::bench {

bool writePlotPng(const std::string& path, const std::vector<Series>& series, const PlotOptions& options) {
    if (std::getenv("DISPLAY") == nullptr) {
        std::cerr << "no X display: " << path << " not drawn (run under xvfb-run)\n";
        return false;
    }
    static const unsigned char colours[][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                               {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
    vtkNew<vtkContextView> view;
    view->GetRenderer()->SetBackground(1, 1, 1);
    view->GetRenderWindow()->SetSize(options.width, options.height);
    view->GetRenderWindow()->SetOffScreenRendering(1);
    vtkNew<vtkChartXY> chart;
    view->GetScene()->AddItem(chart);
    chart->SetTitle(options.title);
    chart->SetShowLegend(true);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(options.xLabel);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(options.yLabel);
    chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(options.logX);
    chart->GetAxis(vtkAxis::LEFT)->SetLogScale(options.logY);
    int index = 0;
    for (const auto& s : series) {
        vtkNew<vtkTable> table;
        vtkNew<vtkDoubleArray> xs, ys;
        xs->SetName("x");
        ys->SetName(s.name.c_str());
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            if ((options.logX && !(s.x[i] > 0)) || (options.logY && !(s.y[i] > 0))) continue;
            xs->InsertNextValue(s.x[i]);
            ys->InsertNextValue(s.y[i]);
        }
        table->AddColumn(xs);
        table->AddColumn(ys);
        vtkPlot* plot = chart->AddPlot(s.line ? vtkChart::LINE : vtkChart::POINTS);
        plot->SetInputData(table, 0, 1);
        const auto* c = colours[index++ % 8];
        plot->SetColor(c[0], c[1], c[2], 255);
        plot->SetWidth(2.0);
    }
    view->GetRenderWindow()->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(view->GetRenderWindow());
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    return true;
}

}  // namespace planner::bench
