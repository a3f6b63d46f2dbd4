"""Regression images: VTK's own comparison (vtkTesting) of a render window against a baseline PNG."""
import tempfile

from vtkmodules.vtkTestingRendering import vtkTesting


def image_error(window, baseline, threshold):
    """vtkTesting's comparison of the window against a baseline PNG: returns (passed, error).
    The error is vtkImageDifference's, summed over the image after its small-shift search; 0 for
    identical renderings."""
    testing = vtkTesting()
    for argument in ("-V", baseline, "-T", tempfile.gettempdir()):
        testing.AddArgument(argument)
    testing.SetRenderWindow(window)
    window.Render()
    result = testing.RegressionTest(threshold)
    return result == vtkTesting.PASSED, testing.GetImageDifference()


def lit_image_error(window, baseline, pixel_threshold=16):
    """The thresholded error of vtkImageDifference between the window and a baseline PNG, with a
    per-pixel threshold (summed over R, G, B, 0 to 765) far below vtkTesting's 105: VTK 9.2's
    vtkTesting ignores smooth brightness changes of up to 105, which is most of what a wrong
    radiosity solution changes. Pixel shifts of one are still forgiven (AllowShift). Returns
    (error, image, difference) with the two images as vtkImageData."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageDifference

    from fcr.rendering import window_image

    image = window_image(window)
    reader = vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    difference = vtkImageDifference()
    difference.SetInputData(image)
    difference.SetImageConnection(reader.GetOutputPort())
    difference.SetThreshold(pixel_threshold)
    difference.AllowShiftOn()
    difference.AveragingOff()
    difference.Update()
    return difference.GetThresholdedError(), image, difference.GetOutput()
