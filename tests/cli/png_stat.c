/* png_stat - count pixels in a box of a PNG screenshot (for report_check.py).
 *
 * usage: png_stat FILE.png X Y W H [RRGGBB...]
 * prints "size W H", "inked N" (pixels in the box darker than 235 in some
 * channel, i.e. not background) and, per colour, "RRGGBB N" (pixels within
 * 40 of it in every channel). Exit 1 on a file it cannot read.
 *
 * The reader follows the standards, written from them: PNG (RFC 2083: the
 * IHDR, IDAT chunks; scanline filters None, Sub, Up, Average, Paeth; 8-bit
 * RGB or RGBA, not interlaced) and zlib/DEFLATE (RFC 1950, RFC 1951: stored,
 * fixed and dynamic Huffman blocks, decoded canonically by code length).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- DEFLATE (RFC 1951) ------------------------------------------------- */

typedef struct {
    const unsigned char *in;
    size_t n, pos;
    unsigned bits, nbits;
    unsigned char *out;
    size_t olen, ocap;
    int bad;
} inf_t;

static unsigned getbits(inf_t *s, unsigned k)
{
    while (s->nbits < k) {
        if (s->pos >= s->n) { s->bad = 1; return 0; }
        s->bits |= (unsigned)s->in[s->pos++] << s->nbits;
        s->nbits += 8;
    }
    unsigned v = s->bits & ((1u << k) - 1);
    s->bits >>= k;
    s->nbits -= k;
    return v;
}

static void put(inf_t *s, unsigned char c)
{
    if (s->olen == s->ocap) {
        s->ocap = s->ocap ? 2 * s->ocap : 1 << 20;
        unsigned char *p = realloc(s->out, s->ocap);
        if (!p) { s->bad = 1; return; }
        s->out = p;
    }
    s->out[s->olen++] = c;
}

/* A canonical Huffman code: count[len] codes of each length, symbols in order. */
typedef struct {
    short count[16], sym[320];
} huff_t;

static void huff_build(huff_t *h, const unsigned char *len, int n)
{
    short offs[16];
    memset(h->count, 0, sizeof h->count);
    for (int i = 0; i < n; i++) h->count[len[i]]++;
    h->count[0] = 0;
    offs[1] = 0;
    for (int l = 1; l < 15; l++) offs[l + 1] = (short)(offs[l] + h->count[l]);
    for (int i = 0; i < n; i++)
        if (len[i]) h->sym[offs[len[i]]++] = (short)i;
}

static int decode(inf_t *s, const huff_t *h)
{
    int code = 0, first = 0, index = 0;
    for (int l = 1; l < 16; l++) {
        code |= (int)getbits(s, 1);
        int c = h->count[l];
        if (code - c < first) return h->sym[index + (code - first)];
        index += c;
        first = (first + c) << 1;
        code <<= 1;
        if (s->bad) return -1;
    }
    s->bad = 1;
    return -1;
}

static const short lbase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
                                35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const short lext[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const short dbase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
                                257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const short dext[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

static void codes(inf_t *s, const huff_t *lit, const huff_t *dist)
{
    for (;;) {
        int sym = decode(s, lit);
        if (s->bad || sym == 256) return;
        if (sym < 256) { put(s, (unsigned char)sym); continue; }
        sym -= 257;
        if (sym >= 29) { s->bad = 1; return; }
        size_t len = (size_t)lbase[sym] + getbits(s, (unsigned)lext[sym]);
        int d = decode(s, dist);
        if (d < 0 || d >= 30) { s->bad = 1; return; }
        size_t back = (size_t)dbase[d] + getbits(s, (unsigned)dext[d]);
        if (back > s->olen) { s->bad = 1; return; }
        while (len-- && !s->bad) put(s, s->out[s->olen - back]);
    }
}

static void block_dynamic(inf_t *s)
{
    static const unsigned char order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    unsigned char len[320];
    huff_t lc, lit, dist;
    int nlen = (int)getbits(s, 5) + 257, ndist = (int)getbits(s, 5) + 1, ncode = (int)getbits(s, 4) + 4;
    memset(len, 0, sizeof len);
    for (int i = 0; i < ncode; i++) len[order[i]] = (unsigned char)getbits(s, 3);
    huff_build(&lc, len, 19);
    memset(len, 0, sizeof len);
    for (int i = 0; i < nlen + ndist && !s->bad;) {
        int sym = decode(s, &lc), rep = 0;
        unsigned char v = 0;
        if (sym < 0) return;
        if (sym < 16) { len[i++] = (unsigned char)sym; continue; }
        if (sym == 16) {
            if (i == 0) { s->bad = 1; return; }
            v = len[i - 1];
            rep = 3 + (int)getbits(s, 2);
        } else if (sym == 17) rep = 3 + (int)getbits(s, 3);
        else rep = 11 + (int)getbits(s, 7);
        if (i + rep > nlen + ndist) { s->bad = 1; return; }
        while (rep--) len[i++] = v;
    }
    huff_build(&lit, len, nlen);
    huff_build(&dist, len + nlen, ndist);
    codes(s, &lit, &dist);
}

static void block_fixed(inf_t *s)
{
    unsigned char len[320];
    huff_t lit, dist;
    int i = 0;
    for (; i < 144; i++) len[i] = 8;
    for (; i < 256; i++) len[i] = 9;
    for (; i < 280; i++) len[i] = 7;
    for (; i < 288; i++) len[i] = 8;
    huff_build(&lit, len, 288);
    for (i = 0; i < 30; i++) len[i] = 5;
    huff_build(&dist, len, 30);
    codes(s, &lit, &dist);
}

static int inflate_zlib(const unsigned char *in, size_t n, unsigned char **out, size_t *olen)
{
    inf_t s = {in, n, 2, 0, 0, NULL, 0, 0, 0};   /* skip the zlib header (RFC 1950) */
    if (n < 2 || (in[0] & 15) != 8) return -1;
    int last;
    do {
        last = (int)getbits(&s, 1);
        unsigned type = getbits(&s, 2);
        if (type == 0) {
            s.bits = s.nbits = 0;
            if (s.pos + 4 > s.n) return -1;
            size_t len = s.in[s.pos] | (size_t)s.in[s.pos + 1] << 8;
            s.pos += 4;
            if (s.pos + len > s.n) return -1;
            while (len--) put(&s, s.in[s.pos++]);
        } else if (type == 1) block_fixed(&s);
        else if (type == 2) block_dynamic(&s);
        else s.bad = 1;
    } while (!last && !s.bad);
    if (s.bad) { free(s.out); return -1; }
    *out = s.out;
    *olen = s.olen;
    return 0;
}

/* ---- PNG (RFC 2083) ----------------------------------------------------- */

static unsigned long be32(const unsigned char *p) { return (unsigned long)p[0] << 24 | p[1] << 16 | p[2] << 8 | p[3]; }

int main(int argc, char **argv)
{
    if (argc < 6) { fprintf(stderr, "usage: png_stat FILE.png X Y W H [RRGGBB...]\n"); return 2; }
    FILE *f = fopen(argv[1], "rb");
    if (!f) { perror(argv[1]); return 1; }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    rewind(f);
    unsigned char *d = malloc((size_t)size), *idat = malloc((size_t)size);
    if (!d || !idat || fread(d, 1, (size_t)size, f) != (size_t)size) { fprintf(stderr, "%s: cannot read\n", argv[1]); return 1; }
    fclose(f);
    if (size < 8 || memcmp(d, "\x89PNG\r\n\x1a\n", 8)) { fprintf(stderr, "%s: not a PNG\n", argv[1]); return 1; }
    unsigned long w = 0, h = 0;
    int bpp = 0;
    size_t ni = 0;
    for (long pos = 8; pos + 12 <= size;) {
        unsigned long n = be32(d + pos);
        const unsigned char *body = d + pos + 8;
        if (pos + 12 + (long)n > size) break;
        if (!memcmp(d + pos + 4, "IHDR", 4)) {
            w = be32(body), h = be32(body + 4);
            if (body[8] != 8 || (body[9] != 2 && body[9] != 6) || body[12]) {
                fprintf(stderr, "%s: want 8-bit RGB(A), not interlaced\n", argv[1]);
                return 1;
            }
            bpp = body[9] == 2 ? 3 : 4;
        } else if (!memcmp(d + pos + 4, "IDAT", 4)) {
            memcpy(idat + ni, body, n);
            ni += n;
        }
        pos += 12 + (long)n;
    }
    unsigned char *raw;
    size_t rlen;
    size_t stride = w * (size_t)bpp;
    if (!bpp || inflate_zlib(idat, ni, &raw, &rlen) || rlen < h * (stride + 1)) {
        fprintf(stderr, "%s: bad image data\n", argv[1]);
        return 1;
    }
    unsigned char *img = calloc(h ? h : 1, stride), *prev = calloc(stride ? stride : 1, 1);
    for (unsigned long y = 0; y < h; y++) {
        const unsigned char *src = raw + y * (stride + 1) + 1;
        unsigned char *row = img + y * stride, *up = y ? img + (y - 1) * stride : prev;
        int ft = raw[y * (stride + 1)];
        for (size_t i = 0; i < stride; i++) {
            int a = i >= (size_t)bpp ? row[i - (size_t)bpp] : 0, b = up[i], c = i >= (size_t)bpp ? up[i - (size_t)bpp] : 0;
            int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
            int pred = ft == 1 ? a : ft == 2 ? b : ft == 3 ? (a + b) / 2 : ft == 4 ? (pa <= pb && pa <= pc ? a : pb <= pc ? b : c) : 0;
            row[i] = (unsigned char)(src[i] + pred);
        }
    }
    long x0 = atol(argv[2]), y0 = atol(argv[3]), bw = atol(argv[4]), bh = atol(argv[5]);
    int nc = argc - 6;
    long inked = 0, *hits = calloc((size_t)nc + 1, sizeof *hits);
    int (*col)[3] = calloc((size_t)nc + 1, sizeof *col);
    for (int k = 0; k < nc; k++) {
        unsigned v = (unsigned)strtoul(argv[6 + k], NULL, 16);
        col[k][0] = (int)(v >> 16 & 255), col[k][1] = (int)(v >> 8 & 255), col[k][2] = (int)(v & 255);
    }
    for (long y = y0; y < y0 + bh && y < (long)h; y++)
        for (long x = x0; x < x0 + bw && x < (long)w; x++) {
            const unsigned char *p = img + (size_t)y * stride + (size_t)x * (size_t)bpp;
            if (p[0] < 235 || p[1] < 235 || p[2] < 235) inked++;
            for (int k = 0; k < nc; k++)
                if (abs(p[0] - col[k][0]) <= 40 && abs(p[1] - col[k][1]) <= 40 && abs(p[2] - col[k][2]) <= 40) hits[k]++;
        }
    printf("size %lu %lu\ninked %ld\n", w, h, inked);
    for (int k = 0; k < nc; k++) printf("%s %ld\n", argv[6 + k], hits[k]);
    return 0;
}
