#!/usr/bin/env python3
"""Renders a close-up of a fat-grafting result, as a surgeon would look at it.

Usage (Debian's python3 with python3-vtk9, under X or xvfb-run):
  /usr/bin/python3 scripts/render-closeup.py OUT_DIR OUT.png|OUT.jpg [--mm-per-unit 50] [--angle 35] [--size 900]
      [--input THE_INPUT_MODEL]

Reads OUT_DIR/report.json (the markers, in mm) and OUT_DIR/result.ply (the input's unit), looks
at the outline's centre from outside along the surface normal there, tilted by --angle degrees
so the graft's relief shows in profile, with raking light. --mm-per-unit: millimetres per unit of
result.ply (100 for dm, 1 for mm, 50 for the shared head loaded with --units dm --scale 0.5).
"""
import argparse
import json
import math
import os

import vtk


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out_dir")
    ap.add_argument("png")
    ap.add_argument("--mm-per-unit", type=float, default=100.0)
    ap.add_argument("--angle", type=float, default=35.0)
    ap.add_argument("--size", type=int, default=900)
    ap.add_argument("--input", help="also render the input model beside the result (same camera)")
    a = ap.parse_args()

    report = json.load(open(os.path.join(a.out_dir, "report.json")))
    report = report.get("report", report)
    pts = [[c / a.mm_per_unit for c in m["position_mm"]] for m in report["markers"]]
    centre = [sum(p[k] for p in pts) / len(pts) for k in range(3)]
    radius = max(math.dist(p, centre) for p in pts)

    def load(path):
        r = vtk.vtkPLYReader()
        r.SetFileName(path)
        n = vtk.vtkPolyDataNormals()
        n.SetInputConnection(r.GetOutputPort())
        n.SplittingOff()
        n.Update()
        return n.GetOutput()

    result = load(os.path.join(a.out_dir, "result.ply"))
    # The outward normal at the outline: the mean normal of the vertices within it, turned
    # away from the model's centre (a scan's triangles may face either way).
    loc = vtk.vtkPointLocator()
    loc.SetDataSet(result)
    loc.BuildLocator()
    ids = vtk.vtkIdList()
    loc.FindPointsWithinRadius(radius, centre, ids)
    normals = result.GetPointData().GetNormals()
    normal = [0.0, 0.0, 0.0]
    for i in range(ids.GetNumberOfIds()):
        n = normals.GetTuple3(ids.GetId(i))
        normal = [normal[k] + n[k] for k in range(3)]
    middle = result.GetCenter()
    if sum(normal[k] * (centre[k] - middle[k]) for k in range(3)) < 0:
        normal = [-c for c in normal]
    length = math.sqrt(sum(c * c for c in normal)) or 1.0
    normal = [c / length for c in normal]
    meshes = [result] + ([load(a.input)] if a.input else [])

    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(a.size * len(meshes), a.size)
    for i, mesh in enumerate(meshes):
        ren = vtk.vtkRenderer()
        ren.SetViewport(i / len(meshes), 0, (i + 1) / len(meshes), 1)
        ren.SetBackground(0.12, 0.13, 0.15)
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(mesh)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        prop.SetColor(0.93, 0.78, 0.68)
        prop.SetSpecular(0.15)
        edges = vtk.vtkActor()
        em = vtk.vtkPolyDataMapper()
        ex = vtk.vtkExtractEdges()
        ex.SetInputData(mesh)
        em.SetInputConnection(ex.GetOutputPort())
        edges.SetMapper(em)
        edges.GetProperty().SetColor(0.35, 0.25, 0.2)
        edges.GetProperty().SetOpacity(0.25)
        ren.AddActor(actor)
        ren.AddActor(edges)
        cam = ren.GetActiveCamera()
        cam.SetFocalPoint(*centre)
        d = 4.0 * radius
        cam.SetPosition(*[centre[k] + d * normal[k] for k in range(3)])
        cam.SetViewUp(0, 1, 0)
        cam.Azimuth(a.angle)
        cam.SetViewAngle(30)
        cam.SetClippingRange(0.05 * d, 5 * d)
        light = vtk.vtkLight()
        light.SetLightTypeToCameraLight()
        light.SetPosition(-1, 1, 0.6)
        ren.AddLight(light)
        win.AddRenderer(ren)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    writer = vtk.vtkJPEGWriter() if a.png.lower().endswith((".jpg", ".jpeg")) else vtk.vtkPNGWriter()
    writer.SetFileName(a.png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()
