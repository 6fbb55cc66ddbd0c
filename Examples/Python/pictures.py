"""Off-screen pictures for the example scripts: a line drawn as a tube, a
surface coloured by InterventionRegion, a caption in a corner and a window
saved as PNG, written once for all of them."""
import vtk

from virtualintervention.plan_cases import REGION_COLOURS, colour_mapper_by_region


def add_tube(renderer, line, radius, color, sides=10):
    tube = vtk.vtkTubeFilter()
    tube.SetInputData(line)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(sides)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(tube.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(color)
    renderer.AddActor(actor)


def colour_by_region(mapper, surface):
    """Colours the mapper's cells by the surface's InterventionRegion, where
    it has one; returns whether it had."""
    if surface.GetCellData().GetArray("InterventionRegion") is None:
        return False
    colour_mapper_by_region(mapper)
    mapper.ScalarVisibilityOn()
    return True


def add_caption(renderer, caption):
    text = vtk.vtkTextActor()
    text.SetInput(caption)
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    text.SetPosition(10, 10)
    renderer.AddActor2D(text)


def save_window(window, path):
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def add_surface(renderer, surface, opacity=1.0):
    """The surface coloured by InterventionRegion where it has the array."""
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.ScalarVisibilityOff()
    colour_by_region(mapper, surface)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(REGION_COLOURS[0])
    actor.GetProperty().SetOpacity(opacity)
    renderer.AddActor(actor)


def add_ball(renderer, centre, radius):
    ball = vtk.vtkSphereSource()
    ball.SetCenter(centre)
    ball.SetRadius(radius)
    ball.SetThetaResolution(24)
    ball.SetPhiResolution(24)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(ball.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.1, 0.2, 0.7)
    renderer.AddActor(actor)


def before_and_after_window(width, height):
    """An offscreen window with two white renderers side by side."""
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    renderers = []
    for xmin, xmax in ((0.0, 0.5), (0.5, 1.0)):
        renderer = vtk.vtkRenderer()
        renderer.SetViewport(xmin, 0.0, xmax, 1.0)
        renderer.SetBackground(1.0, 1.0, 1.0)
        window.AddRenderer(renderer)
        renderers.append(renderer)
    return window, renderers
