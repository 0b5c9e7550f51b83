// Page entry (temporary harness check): clears the viewport through WebGL2.
const canvas = document.getElementById('viewport') as HTMLCanvasElement;
canvas.width = 320;
canvas.height = 200;
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true });
if (!gl) throw new Error('WebGL2 unavailable');
gl.clearColor(0.2, 0.4, 0.6, 1);
gl.clear(gl.COLOR_BUFFER_BIT);
document.body.dataset.ready = 'true';
