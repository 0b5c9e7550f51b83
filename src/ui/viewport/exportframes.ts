// The export's offscreen frames behind a door that opens on the first export:
// exportview.ts (the scene copy, its engine, the offscreen draw list) loads
// when an export begins, not with the page.
// Invariants: render() is only called between a resolved begin() and end()
// (the export jobs' contract), so the view exists whenever it is called;
// end() before any begin() does nothing.
// Cost: one dynamic import on the first export; then a forwarding call.
import type { Renderer } from '../../render';
import type { Scene } from '../../scene';
import type { CameraFn, ExportView } from './exportview';

/** ExportFrames (ui/files/exportjob.ts) whose ExportView loads on the first begin(). */
export class LazyExportFrames {
  private view: ExportView | null = null;

  constructor(private readonly renderer: Renderer, private readonly camera: CameraFn) {}

  async begin(scene: Scene, width: number, height: number): Promise<void> {
    if (!this.view) {
      const { ExportView } = await import('./exportview');
      this.view ??= new ExportView(this.renderer, this.camera);
    }
    await this.view.begin(scene, width, height);
  }

  render(frame: number, out?: Uint8Array): Uint8Array {
    return this.view!.render(frame, out);
  }

  end(): void {
    this.view?.end();
  }
}
