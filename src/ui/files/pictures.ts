// Pictures from rendered frames: PNG files (through a 2D canvas, lossless)
// and a zip of PNGs (fflate, stored: PNG data is already compressed). Loaded
// on demand with fflate, so the studio's first load carries neither.
// Invariants: a PNG holds exactly the pixels it was given (opaque RGBA
// through putImageData in sRGB, so nothing is premultiplied or converted);
// zip entries carry a fixed date (1980-01-01, the earliest a zip can hold)
// so the same frames give the same bytes.
// Cost: one PNG encode per frame (the browser's, O(pixels)); the zip is
// held in memory as the list of its chunks until the Blob is made.
import { Zip, ZipPassThrough } from 'fflate';

/** The date every zip entry carries (local time, as zip stores it). */
const ZIP_DATE = new Date(1980, 0, 1, 0, 0, 0);

/** A PNG file of `pixels` (RGBA, top row first, width x height). */
export async function encodePng(pixels: Uint8Array, width: number, height: number): Promise<Blob> {
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d', { colorSpace: 'srgb' });
  if (!context) throw new Error('this browser has no 2D canvas for writing PNG files');
  const clamped = new Uint8ClampedArray(pixels.buffer as ArrayBuffer, pixels.byteOffset, width * height * 4);
  context.putImageData(new ImageData(clamped, width, height, { colorSpace: 'srgb' }), 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}

/** A zip file built entry by entry in memory. */
export class ZipWriter {
  private readonly chunks: Uint8Array[] = [];
  private readonly zip: Zip;
  private failure: Error | null = null;
  private ended = false;

  constructor() {
    this.zip = new Zip((err, data, final) => {
      if (err) this.failure = err;
      else this.chunks.push(data);
      if (final) this.ended = true;
    });
  }

  /** Adds a file (stored without compression). */
  add(name: string, data: Uint8Array): void {
    if (this.failure) throw this.failure;
    const entry = new ZipPassThrough(name);
    entry.mtime = ZIP_DATE;
    this.zip.add(entry);
    entry.push(data, true);
  }

  /** Finishes the zip and returns it. */
  finish(): Blob {
    this.zip.end();
    if (this.failure) throw this.failure;
    if (!this.ended) throw new Error('the zip writer did not finish');
    return new Blob(this.chunks as BlobPart[], { type: 'application/zip' });
  }
}
