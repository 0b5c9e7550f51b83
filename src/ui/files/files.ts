// Files in and out of the page: drag-and-drop anywhere (with a visible drop
// highlight) and saving through an ordinary download (an <a download> with a
// blob URL, which every browser and Playwright treat as a download).
// Invariants: only drags carrying files light the highlight; the highlight
// clears on drop, on leaving the window and on Escape; a blob URL is revoked
// after the download starts.
// Cost: O(1) per drag event; saving copies the text into one Blob.
import { el } from '../widgets/dom';

/** Starts a download of `text` as `fileName`. */
export function downloadText(fileName: string, text: string, type = 'application/json'): void {
  downloadBlob(fileName, new Blob([text], { type }));
}

/** Starts a download of `bytes` as `fileName`. */
export function downloadBytes(fileName: string, bytes: Uint8Array, type: string): void {
  downloadBlob(fileName, new Blob([bytes as Uint8Array<ArrayBuffer>], { type }));
}

/** Starts a download of `blob` as `fileName`. */
export function downloadBlob(fileName: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = el('a', { attrs: { href: url, download: fileName } });
  a.style.display = 'none';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** The whole-page drop target and its highlight. */
export class DropZone {
  readonly element: HTMLElement;
  private depth = 0;

  /** Listens on `target` (usually document.body) and reports the dropped files (a scene with its .bin, images or OBJs). */
  constructor(target: HTMLElement, onFiles: (files: File[]) => void) {
    this.element = el('div', { class: 'drop-highlight', testid: 'drop-highlight', attrs: { 'aria-hidden': 'true' } }, [
      el('div', { class: 'drop-message', text: 'Drop a scene file to open it' }),
    ]);
    this.element.hidden = true;
    target.addEventListener('dragenter', (e) => {
      if (!carriesFiles(e)) return;
      e.preventDefault();
      this.depth++;
      this.element.hidden = false;
    });
    target.addEventListener('dragover', (e) => {
      if (!carriesFiles(e)) return;
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
      this.element.hidden = false;
    });
    target.addEventListener('dragleave', () => {
      this.depth = Math.max(0, this.depth - 1);
      if (this.depth === 0) this.element.hidden = true;
    });
    target.addEventListener('drop', (e) => {
      e.preventDefault();
      this.reset();
      const files = Array.from(e.dataTransfer?.files ?? []);
      if (files.length > 0) onFiles(files);
    });
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.reset();
    });
  }

  private reset(): void {
    this.depth = 0;
    this.element.hidden = true;
  }
}

function carriesFiles(e: DragEvent): boolean {
  return Array.from(e.dataTransfer?.types ?? []).includes('Files');
}
