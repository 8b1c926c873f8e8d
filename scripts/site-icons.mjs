// The web app manifest's icons, drawn at build time: `node scripts/site-icons.mjs DIR` writes
// DIR/icon-192.png and DIR/icon-512.png (a deck under the sine half-wave of its first mode, white
// and light blue on the masthead's dark blue). Plain RGBA PNG written with node's zlib, no
// dependency; the same bytes on every build, so the site's build id does not change with them.
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { deflateSync } from "node:zlib";

const BACKGROUND = [0x17, 0x32, 0x4d];
const DECK = [0xff, 0xff, 0xff];
const MODE = [0x8f, 0xc1, 0xf2];

const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k += 1) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

/** CRC-32 of PNG chunks (ISO 3309, the PNG specification's Annex D). */
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, "ascii");
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, crc]);
}

/** A PNG of `size` × `size` RGBA pixels from `pixel(x, y) → [r, g, b]`. */
function png(size, pixel) {
  const rows = Buffer.alloc(size * (1 + size * 4));
  for (let y = 0; y < size; y += 1) {
    const row = y * (1 + size * 4);
    rows[row] = 0; // filter: none
    for (let x = 0; x < size; x += 1) {
      const [r, g, b] = pixel(x, y);
      rows.set([r, g, b, 255], row + 1 + x * 4);
    }
  }
  const header = Buffer.alloc(13);
  header.writeUInt32BE(size, 0);
  header.writeUInt32BE(size, 4);
  header.set([8, 6, 0, 0, 0], 8); // 8 bits, RGBA, deflate, adaptive filtering, no interlace
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk("IHDR", header),
    chunk("IDAT", deflateSync(rows, { level: 9 })),
    chunk("IEND", Buffer.alloc(0)),
  ]);
}

/** The drawing, in units of the icon's size (inside the maskable safe zone, the middle 80 %). */
function icon(size) {
  return png(size, (px, py) => {
    const x = (px + 0.5) / size;
    const y = (py + 0.5) / size;
    const inSpan = x >= 0.2 && x <= 0.8;
    if (inSpan && y >= 0.62 && y <= 0.68) return DECK;
    if ((x >= 0.2 && x <= 0.25) || (x >= 0.75 && x <= 0.8)) if (y > 0.68 && y <= 0.78) return DECK;
    const wave = 0.62 - 0.22 * Math.sin((Math.PI * (x - 0.2)) / 0.6);
    if (inSpan && Math.abs(y - wave) <= 0.025) return MODE;
    return BACKGROUND;
  });
}

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node scripts/site-icons.mjs DIR");
  process.exit(2);
}
mkdirSync(dir, { recursive: true });
for (const size of [192, 512]) writeFileSync(join(dir, `icon-${size}.png`), icon(size));
