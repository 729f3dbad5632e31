"""VTK's own GPU ray caster, maximum-intensity blending on the wavelet, matches
its baseline (a Python regression image test)."""
import bvtest
import scenes

window, mapper = scenes.wavelet_scene(bvtest.render_window(256, 256), blend="mip", shade=False)
window.Render()
bvtest.regression(window, "GPURayCastShadedMIP")
