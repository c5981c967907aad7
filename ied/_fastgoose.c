/* The optional C accelerator, what a daemon does per frame:
 *   - the GOOSE codec: decode an APDU or a whole frame, encode a GoosePdu or a publisher's
 *     fields into a frame, stamp a UtcTime (ied/goose/pdu.py, ied/data.py);
 *   - the SV codec: decode a savPdu or a whole frame (ied/sv/pdu.py);
 *   - the subscribers' supervision of a decoded frame (ied/goose/subscriber.py,
 *     ied/sv/subscriber.py);
 *   - a relay's at-rest sample taker (ied/relay/node.py);
 *   - the TPACKET_V2 ring reader and the sendmmsg batch sender (ied/link/raw.py).
 *
 * The Python named beside each is the reference and the only place that explains a
 * rejection. This module takes the common, well-formed case quickly and declines in one way
 * only: its functions answer None, "not taken, run the Python reference", whenever anything
 * is unusual (an error, a rare Data type, an odd length form), before any effect. It must
 * never accept what the reference rejects; tests check that differentially.
 *
 * ied/_accel.py alone imports it (IED_PURE_PYTHON=1 keeps it out) and configures it once,
 * on its first call that needs it: the Python types its results are made of (in the field
 * order FIELDS below names, which ied/_accel.py checks) and the event kinds and reasons it
 * reports, as the very str objects ied/supervision.py defines. It reads the Python state it
 * is handed by public attribute names, which the classes there document.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <linux/if_packet.h>
#include <sys/socket.h>
#include <errno.h>

/* Declining: a function that returns an object answers decline() (a new reference to None);
 * one that returns an int answers DECLINE, and 0 when done, -1 with an exception set. */
static PyObject *decline(void) { Py_RETURN_NONE; }
#define DECLINE 1

/* ---- What ied/_accel.py hands over: configuration(), on the first call that needs it ---- */

static PyObject *DataType, *BitStringType, *UtcTimeType, *HeaderType, *PduType, *FrameType,
    *AsduType, *SvFrameType, *EventType;
static PyObject *reference_encoder; /* ied.data.encode_data, for the rare types */
static PyObject *K_accepted, *K_rejected, *K_gap, *K_recovered, *K_restart, *K_missed;
static PyObject *R_first, *R_new_state, *R_retransmission, *R_sample, *R_not_subscribed,
    *R_simulation, *R_dat_set, *R_conf_rev, *R_entries, *R_replay, *R_duplicate,
    *R_out_of_order, *R_sqnum_reset, *R_stnum_reset, *R_stnum_gap, *R_smpcnt_gap,
    *R_after_stale, *R_after_loss, *R_ahead_older_t;
static PyObject *KEY_accepted_sample; /* (Kind.ACCEPTED, Reason.SAMPLE) */

/* configuration()[key], or that object's attribute `attribute` where one is named. */
static const struct { const char *key, *attribute; PyObject **to; } HANDED[] = {
    {"Data", NULL, &DataType}, {"BitString", NULL, &BitStringType},
    {"UtcTime", NULL, &UtcTimeType}, {"Header", NULL, &HeaderType},
    {"GoosePdu", NULL, &PduType}, {"GooseFrame", NULL, &FrameType},
    {"SvAsdu", NULL, &AsduType}, {"SvFrame", NULL, &SvFrameType},
    {"WireEvent", NULL, &EventType},
    {"encode_data", NULL, &reference_encoder},
    {"Kind", "ACCEPTED", &K_accepted}, {"Kind", "REJECTED", &K_rejected},
    {"Kind", "GAP", &K_gap}, {"Kind", "RECOVERED", &K_recovered},
    {"Kind", "RESTART", &K_restart}, {"Kind", "MISSED_CHANGE", &K_missed},
    {"Reason", "FIRST", &R_first}, {"Reason", "NEW_STATE", &R_new_state},
    {"Reason", "RETRANSMISSION", &R_retransmission}, {"Reason", "SAMPLE", &R_sample},
    {"Reason", "NOT_SUBSCRIBED", &R_not_subscribed}, {"Reason", "SIMULATION", &R_simulation},
    {"Reason", "DAT_SET_MISMATCH", &R_dat_set}, {"Reason", "CONF_REV_MISMATCH", &R_conf_rev},
    {"Reason", "ENTRIES_CONFIG_MISMATCH", &R_entries}, {"Reason", "REPLAY", &R_replay},
    {"Reason", "DUPLICATE", &R_duplicate}, {"Reason", "OUT_OF_ORDER", &R_out_of_order},
    {"Reason", "SQNUM_RESET", &R_sqnum_reset}, {"Reason", "STNUM_RESET", &R_stnum_reset},
    {"Reason", "STNUM_GAP", &R_stnum_gap}, {"Reason", "SMPCNT_GAP", &R_smpcnt_gap},
    {"Reason", "FRAME_AFTER_STALE", &R_after_stale},
    {"Reason", "SAMPLE_AFTER_LOSS", &R_after_loss},
    {"Reason", "STNUM_AHEAD_OLDER_T", &R_ahead_older_t},
};

static PyObject *configuration; /* ied._accel.configuration, from configure_from */
static int configured;

static int configure_now(void) {
    if (configuration == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "not configured: use this module through ied._accel");
        return -1;
    }
    PyObject *handed = PyObject_CallNoArgs(configuration);
    if (handed == NULL) return -1;
    int rc = 0;
    if (!PyDict_Check(handed)) {
        PyErr_SetString(PyExc_TypeError, "configuration() must return a dict");
        rc = -1;
    }
    for (size_t i = 0; rc == 0 && i < sizeof HANDED / sizeof *HANDED; i++) {
        PyObject *obj = PyDict_GetItemString(handed, HANDED[i].key); /* borrowed */
        if (obj == NULL) {
            PyErr_Format(PyExc_KeyError, "configuration() hands over no %s", HANDED[i].key);
            rc = -1;
        } else if ((obj = HANDED[i].attribute ? PyObject_GetAttrString(obj, HANDED[i].attribute)
                                               : Py_NewRef(obj)) == NULL) {
            rc = -1;
        } else {
            Py_XSETREF(*HANDED[i].to, obj);
        }
    }
    Py_DECREF(handed);
    if (rc == 0) {
        Py_XSETREF(KEY_accepted_sample, PyTuple_Pack(2, K_accepted, R_sample));
        rc = KEY_accepted_sample == NULL ? -1 : 0;
    }
    configured = rc == 0;
    return rc;
}

/* First in every entry point that builds Python objects: false (an exception set) unless the
 * module is configured, which the first such call does. */
#define CONFIGURED() (configured || configure_now() == 0)

/* ---- The Python types read or built by position: their fields, in order (FIELDS) -------- */

static const char *const HEADER_FIELDS[] = {
    "dst", "src", "vlan_id", "vlan_priority", "vlan_dei", "ethertype", "appid", "length",
    "reserved1", "reserved2", "apdu_start", "apdu_stop", NULL};
enum { H_DST = 0, H_APPID = 6, H_RESERVED1 = 8, HEADER_SIZE = 12 };
static const char *const GOOSE_FRAME_FIELDS[] = {"header", "pdu", NULL};
static const char *const SV_FRAME_FIELDS[] = {"header", "asdus", "security", NULL};
static const char *const EVENT_FIELDS[] = {
    "kind", "reason", "stream", "time", "detail", "message", NULL};
static const char *const DATA_FIELDS[] = {"type", "value", NULL};
static const char *const UTC_TIME_FIELDS[] = {"seconds", "fraction", "quality", NULL};
static const char *const BIT_STRING_FIELDS[] = {"bits", NULL};
static const char *const GOOSE_PDU_FIELDS[] = {
    "gocb_ref", "time_allowed_to_live", "dat_set", "t", "st_num", "sq_num", "conf_rev",
    "all_data", "go_id", "simulation", "nds_com", "num_dat_set_entries", "security", NULL};
static const char *const SV_ASDU_FIELDS[] = {
    "sv_id", "smp_cnt", "conf_rev", "smp_synch", "samples", "dat_set", "refr_tm", "smp_rate",
    "smp_mod", "gm_identity", NULL};
static const struct { const char *type; const char *const *fields; } LAYOUTS[] = {
    {"Header", HEADER_FIELDS}, {"GooseFrame", GOOSE_FRAME_FIELDS},
    {"SvFrame", SV_FRAME_FIELDS}, {"WireEvent", EVENT_FIELDS}, {"Data", DATA_FIELDS},
    {"UtcTime", UTC_TIME_FIELDS}, {"BitString", BIT_STRING_FIELDS},
    {"GoosePdu", GOOSE_PDU_FIELDS}, {"SvAsdu", SV_ASDU_FIELDS},
};
static PyObject *PduFields, *AsduFields; /* GOOSE_PDU_FIELDS, SV_ASDU_FIELDS as str tuples */

static PyObject *S_boolean, *S_integer, *S_unsigned, *S_float32, *S_float64, *S_structure,
    *S_array, *S_bitstring, *S_octet, *S_visible, *S_utc;

/* Read tag+length at *pos; content in [*start, *stop). 0 on success, -1 on anything odd. */
static int read_tlv(const unsigned char *b, Py_ssize_t pos, Py_ssize_t end, int *tag,
                    Py_ssize_t *start, Py_ssize_t *stop) {
    if (pos + 2 > end) return -1;
    *tag = b[pos];
    if ((*tag & 0x1F) == 0x1F) return -1;
    Py_ssize_t n = b[pos + 1];
    pos += 2;
    if (n & 0x80) {
        int count = (int)(n & 0x7F);
        if (count == 0 || count > 4 || pos + count > end) return -1;
        n = 0;
        for (int i = 0; i < count; i++) n = (n << 8) | b[pos + i];
        pos += count;
    }
    if (pos + n > end) return -1;
    *start = pos;
    *stop = pos + n;
    return 0;
}

/* Unsigned INTEGER content as accepted by the reference (padding allowed, no sign bit). */
static int read_uint(const unsigned char *b, Py_ssize_t s, Py_ssize_t e, unsigned long long *out) {
    if (e <= s || (b[s] & 0x80)) return -1;
    while (e - s > 1 && b[s] == 0) s++;  /* zero padding */
    if (e - s > 8) return -1;
    unsigned long long v = 0;
    for (Py_ssize_t i = s; i < e; i++) v = (v << 8) | b[i];
    *out = v;
    return 0;
}

/* An instance of a NamedTuple class, built the way tuple.__new__(cls, items) builds it.
 * Steals the references to the items; NULL items (a failed conversion) give NULL. */
static PyObject *named_tuple(PyObject *type, Py_ssize_t n, PyObject **items) {
    PyObject *obj = NULL;
    for (Py_ssize_t i = 0; i < n; i++) if (items[i] == NULL) goto fail;
    obj = ((PyTypeObject *)type)->tp_alloc((PyTypeObject *)type, n);
    if (obj == NULL) goto fail;
    for (Py_ssize_t i = 0; i < n; i++) PyTuple_SET_ITEM(obj, i, items[i]);
    return obj;
fail:
    for (Py_ssize_t i = 0; i < n; i++) Py_XDECREF(items[i]);
    return NULL;
}

static PyObject *make_data(PyObject *kind, PyObject *value) {
    Py_INCREF(kind);
    PyObject *items[2] = {kind, value};
    return named_tuple(DataType, 2, items);
}

static PyObject *make_utc(const unsigned char *t) {
    PyObject *items[3] = {
        PyLong_FromUnsignedLong(((unsigned long)t[0] << 24) | (t[1] << 16) | (t[2] << 8) | t[3]),
        PyLong_FromUnsignedLong((t[4] << 16) | (t[5] << 8) | t[6]), PyLong_FromLong(t[7])};
    return named_tuple(UtcTimeType, 3, items);
}

static PyObject *decode_data(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop, int depth);

static PyObject *decode_one(const unsigned char *b, int tag, Py_ssize_t s, Py_ssize_t e, int depth) {
    Py_ssize_t n = e - s;
    switch (tag) {
    case 0x83: /* boolean */
        if (n != 1) return decline();
        return make_data(S_boolean, PyBool_FromLong(b[s] != 0));
    case 0x85: /* integer */
        if (n < 1 || n > 8) return decline();
        {
            long long v = (signed char)b[s];
            for (Py_ssize_t i = s + 1; i < e; i++) v = (long long)(((unsigned long long)v << 8) | b[i]);
            return make_data(S_integer, PyLong_FromLongLong(v));
        }
    case 0x86: /* unsigned */
        {
            unsigned long long v;
            if (read_uint(b, s, e, &v)) return decline();
            return make_data(S_unsigned, PyLong_FromUnsignedLongLong(v));
        }
    case 0x87: /* floating-point */
        if (n == 5 && b[s] == 8) {
            unsigned char raw[4] = {b[s + 4], b[s + 3], b[s + 2], b[s + 1]};
            float f;
            memcpy(&f, raw, 4);
            return make_data(S_float32, PyFloat_FromDouble((double)f));
        }
        if (n == 9 && b[s] == 11) {
            unsigned char raw[8];
            for (int i = 0; i < 8; i++) raw[i] = b[s + 8 - i];
            double d;
            memcpy(&d, raw, 8);
            return make_data(S_float64, PyFloat_FromDouble(d));
        }
        return decline();
    case 0x84: /* bit-string */
        {
            if (n < 1 || n > 9) return decline();
            int pad = b[s];
            if (pad > 7 || (pad && n == 1)) return decline();
            if (pad && (b[e - 1] & ((1 << pad) - 1))) return decline();
            int nbits = (int)(n - 1) * 8 - pad;
            char bits[64];
            for (int i = 0; i < nbits; i++) bits[i] = (b[s + 1 + i / 8] >> (7 - i % 8)) & 1 ? '1' : '0';
            PyObject *items[1] = {PyUnicode_FromStringAndSize(bits, nbits)};
            return make_data(S_bitstring, named_tuple(BitStringType, 1, items));
        }
    case 0xA1: case 0xA2: /* array, structure */
        {
            PyObject *members = decode_data(b, s, e, depth + 1);
            if (members == NULL || members == Py_None) return members;
            return make_data(tag == 0xA2 ? S_structure : S_array, members);
        }
    case 0x89:
        return make_data(S_octet, PyBytes_FromStringAndSize((const char *)b + s, n));
    case 0x8A:
        for (Py_ssize_t i = s; i < e; i++) if (b[i] & 0x80) return decline();
        return make_data(S_visible, PyUnicode_DecodeASCII((const char *)b + s, n, NULL));
    case 0x91:
        {
            if (n != 8) return decline();
            return make_data(S_utc, make_utc(b + s));
        }
    default:
        return decline();
    }
}

static PyObject *decode_data(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop, int depth) {
    if (depth > 16) return decline();
    PyObject *list = PyList_New(0);
    if (!list) return NULL;
    while (pos < stop) {
        int tag;
        Py_ssize_t s, e;
        if (read_tlv(b, pos, stop, &tag, &s, &e)) { Py_DECREF(list); return decline(); }
        PyObject *item = decode_one(b, tag, s, e, depth);
        if (item == NULL || item == Py_None) { Py_DECREF(list); return item; }
        int rc = PyList_Append(list, item);
        Py_DECREF(item);
        if (rc) { Py_DECREF(list); return NULL; }
        pos = e;
    }
    PyObject *tuple = PyList_AsTuple(list);
    Py_DECREF(list);
    return tuple;
}

/* An instance of a frozen slots dataclass (GoosePdu, SvAsdu): allocated, then its slots
 * set the way object.__setattr__ sets them, in the order of `names`. Steals the values. */
static PyObject *make_slots(PyObject *type, PyObject *names, PyObject **values, Py_ssize_t n) {
    PyObject *obj = NULL;
    for (Py_ssize_t i = 0; i < n; i++) if (values[i] == NULL) goto fail;
    obj = ((PyTypeObject *)type)->tp_alloc((PyTypeObject *)type, 0);
    if (obj == NULL) goto fail;
    for (Py_ssize_t i = 0; i < n; i++)
        if (PyObject_GenericSetAttr(obj, PyTuple_GET_ITEM(names, i), values[i])) {
            Py_CLEAR(obj);
            goto fail;
        }
fail:
    for (Py_ssize_t i = 0; i < n; i++) Py_XDECREF(values[i]);
    return obj;
}

static PyObject *ascii(const unsigned char *b, Py_ssize_t s, Py_ssize_t e) {
    return PyUnicode_DecodeASCII((const char *)b + s, e - s, NULL);
}

/* The GoosePdu in b[pos:stop], None for the reference to decide, or NULL on error. */
static PyObject *apdu(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop) {
    int tag;
    Py_ssize_t start, end;
    if (read_tlv(b, pos, stop, &tag, &start, &end) || tag != 0x61 || end != stop) return decline();
    Py_ssize_t fs[12], fe[12];
    int seen = 0, last = -1;
    pos = start;
    while (pos < end) {
        Py_ssize_t s, e;
        if (read_tlv(b, pos, end, &tag, &s, &e)) return decline();
        int idx;
        if (tag >= 0x80 && tag <= 0x8A) idx = tag - 0x80;
        else if (tag == 0xAB) idx = 11;
        else return decline(); /* security or unknown: the reference handles it */
        if (idx <= last) return decline();
        last = idx;
        fs[idx] = s;
        fe[idx] = e;
        seen |= 1 << idx;
        pos = e;
    }
    /* required: gocbRef TAL datSet t stNum sqNum confRev numDatSetEntries allData */
    const int required = (1 << 0) | (1 << 1) | (1 << 2) | (1 << 4) | (1 << 5) | (1 << 6) |
                         (1 << 8) | (1 << 10) | (1 << 11);
    if ((seen & required) != required || fe[4] - fs[4] != 8) return decline();
    unsigned long long tal, st, sq, cr, ne;
    if (read_uint(b, fs[1], fe[1], &tal) || read_uint(b, fs[5], fe[5], &st) ||
        read_uint(b, fs[6], fe[6], &sq) || read_uint(b, fs[8], fe[8], &cr) ||
        read_uint(b, fs[10], fe[10], &ne))
        return decline();
    int sim = 0, nds = 0;
    if (seen & (1 << 7)) { if (fe[7] - fs[7] != 1) return decline(); sim = b[fs[7]] != 0; }
    if (seen & (1 << 9)) { if (fe[9] - fs[9] != 1) return decline(); nds = b[fs[9]] != 0; }
    for (int f = 0; f <= 3; f++) {
        if (f == 1 || !(seen & (1 << f))) continue;
        for (Py_ssize_t i = fs[f]; i < fe[f]; i++) if (b[i] & 0x80) return decline();
    }
    PyObject *data = decode_data(b, fs[11], fe[11], 0);
    if (data == NULL || data == Py_None) return data;
    if ((unsigned long long)PyTuple_GET_SIZE(data) != ne) { Py_DECREF(data); return decline(); }
    PyObject *goid = Py_None;
    if (seen & (1 << 3)) goid = ascii(b, fs[3], fe[3]);
    else Py_INCREF(goid);
    Py_INCREF(sim ? Py_True : Py_False);
    Py_INCREF(nds ? Py_True : Py_False);
    Py_INCREF(Py_None);
    /* in GOOSE_PDU_FIELDS order */
    PyObject *values[13] = {
        ascii(b, fs[0], fe[0]), PyLong_FromUnsignedLongLong(tal), ascii(b, fs[2], fe[2]),
        make_utc(b + fs[4]), PyLong_FromUnsignedLongLong(st), PyLong_FromUnsignedLongLong(sq),
        PyLong_FromUnsignedLongLong(cr), data, goid, sim ? Py_True : Py_False,
        nds ? Py_True : Py_False, PyLong_FromUnsignedLongLong(ne), Py_None};
    return make_slots(PduType, PduFields, values, 13);
}

typedef PyObject *(*span_decoder)(const unsigned char *, Py_ssize_t, Py_ssize_t);

/* (buf, start, stop) -> what `decode` makes of buf[start:stop], or None for the reference. */
static PyObject *decode_span(PyObject *args, span_decoder decode) {
    Py_buffer view;
    Py_ssize_t pos, stop;
    if (!CONFIGURED() || !PyArg_ParseTuple(args, "y*nn", &view, &pos, &stop)) return NULL;
    PyObject *result = pos >= 0 && stop <= view.len && pos <= stop
                           ? decode(view.buf, pos, stop) : decline();
    PyBuffer_Release(&view);
    return result;
}

/* decode_apdu(buf, start, stop) -> GoosePdu, or None to use the reference. */
static PyObject *decode_apdu(PyObject *self, PyObject *args) {
    return decode_span(args, apdu);
}

static PyObject *mac(const unsigned char *b) {
    return PyBytes_FromStringAndSize((const char *)b, 6);
}

/* The Header of a whole frame whose EtherType is `ethertype`, None, or NULL on error; the
 * APDU's place in *apdu_start, *apdu_stop (from the frame's first byte). Offsets in the Header
 * count from the first EtherType field, as the reference's do. */
static PyObject *frame_header(const unsigned char *b, Py_ssize_t len, int ethertype,
                              Py_ssize_t *apdu_start, Py_ssize_t *apdu_stop) {
    Py_ssize_t p = 12;
    long vid = -1, prio = -1, dei = -1;
    if (len < 14) return decline();
    if (b[12] == 0x81 && b[13] == 0x00) {
        if (len < 16) return decline();
        prio = b[14] >> 5; dei = (b[14] >> 4) & 1; vid = ((b[14] & 0x0F) << 8) | b[15];
        p = 16;
    }
    if (len < p + 10 || ((b[p] << 8) | b[p + 1]) != ethertype) return decline();
    Py_ssize_t length = (b[p + 4] << 8) | b[p + 5];
    *apdu_start = p + 10;
    *apdu_stop = p + 2 + length;
    if (length < 8 || *apdu_stop > len) return decline();
    PyObject *h[HEADER_SIZE] = { /* in HEADER_FIELDS order */
        mac(b), mac(b + 6),
        vid < 0 ? (Py_INCREF(Py_None), Py_None) : PyLong_FromLong(vid),
        prio < 0 ? (Py_INCREF(Py_None), Py_None) : PyLong_FromLong(prio),
        dei < 0 ? (Py_INCREF(Py_None), Py_None) : PyLong_FromLong(dei),
        PyLong_FromLong(ethertype), PyLong_FromLong((b[p + 2] << 8) | b[p + 3]),
        PyLong_FromSsize_t(length),
        PyLong_FromLong((b[p + 6] << 8) | b[p + 7]), PyLong_FromLong((b[p + 8] << 8) | b[p + 9]),
        PyLong_FromSsize_t(*apdu_start - 12), PyLong_FromSsize_t(*apdu_stop - 12)};
    return named_tuple(HeaderType, HEADER_SIZE, h);
}

/* decode_frame(frame) -> GooseFrame, or None to use the reference. */
static PyObject *decode_frame(PyObject *self, PyObject *arg) {
    Py_buffer view;
    if (!CONFIGURED() || PyObject_GetBuffer(arg, &view, PyBUF_SIMPLE)) return NULL;
    Py_ssize_t start, stop;
    PyObject *result = frame_header(view.buf, view.len, 0x88B8, &start, &stop);
    if (result != NULL && result != Py_None) {
        PyObject *frame[2] = {result, apdu(view.buf, start, stop)};
        if (frame[1] == Py_None) { Py_DECREF(result); result = frame[1]; }
        else result = named_tuple(FrameType, 2, frame);
    }
    PyBuffer_Release(&view);
    return result;
}

/* ---- encoding ---------------------------------------------------------------------------- */

typedef struct { unsigned char *p; Py_ssize_t n, cap; } Buf;

static int grow(Buf *w, Py_ssize_t extra) {
    if (w->n + extra <= w->cap) return 0;
    Py_ssize_t cap = (w->cap + extra) * 2;
    unsigned char *p = PyMem_Realloc(w->p, cap);
    if (!p) { PyErr_NoMemory(); return -1; }
    w->p = p;
    w->cap = cap;
    return 0;
}

static int put_len(Buf *w, Py_ssize_t n) {
    if (grow(w, 5)) return -1;
    if (n < 0x80) { w->p[w->n++] = (unsigned char)n; return 0; }
    int k = n <= 0xFF ? 1 : n <= 0xFFFF ? 2 : n <= 0xFFFFFF ? 3 : 4;
    w->p[w->n++] = 0x80 | k;
    for (int i = k - 1; i >= 0; i--) w->p[w->n++] = (unsigned char)(n >> (8 * i));
    return 0;
}

static int put_tlv(Buf *w, int tag, const unsigned char *c, Py_ssize_t n) {
    if (grow(w, n + 6)) return -1;
    w->p[w->n++] = (unsigned char)tag;
    if (put_len(w, n)) return -1;
    memcpy(w->p + w->n, c, n);
    w->n += n;
    return 0;
}

static int put_uint(Buf *w, int tag, unsigned long long v) {
    unsigned char c[9];
    int k = 0;
    unsigned long long x = v;
    do { k++; x >>= 8; } while (x);
    if ((v >> (8 * k - 1)) & 1) k++; /* a leading zero where the top bit is set */
    for (int i = 0; i < k; i++) c[i] = (unsigned char)(i < k - 8 ? 0 : v >> (8 * (k - 1 - i)));
    return put_tlv(w, tag, c, k);
}

static int put_int(Buf *w, int tag, long long v) {
    unsigned char c[8];
    int k = 1;
    while (k < 8) {
        long long lo = -(1LL << (8 * k - 1)), hi = (1LL << (8 * k - 1)) - 1;
        if (v >= lo && v <= hi) break;
        k++;
    }
    for (int i = 0; i < k; i++) c[i] = (unsigned char)((unsigned long long)v >> (8 * (k - 1 - i)));
    return put_tlv(w, tag, c, k);
}

/* Data.type is usually an interned literal, so identity answers; else compare the text. */
static int same(PyObject *kind, PyObject *name) {
    return kind == name || (PyUnicode_Check(kind) && PyUnicode_Compare(kind, name) == 0);
}

static int put_data(Buf *w, PyObject *item, int depth);

static int put_sequence(Buf *w, int tag, PyObject *members, int depth) {
    Buf inner = {NULL, 0, 0};
    PyObject *seq = PySequence_Fast(members, "structure members");
    if (!seq) return -1;
    for (Py_ssize_t i = 0; i < PySequence_Fast_GET_SIZE(seq); i++)
        if (put_data(&inner, PySequence_Fast_GET_ITEM(seq, i), depth + 1)) {
            Py_DECREF(seq); PyMem_Free(inner.p); return -1;
        }
    Py_DECREF(seq);
    int rc = put_tlv(w, tag, inner.p ? inner.p : (unsigned char *)"", inner.n);
    PyMem_Free(inner.p);
    return rc;
}

static int put_data(Buf *w, PyObject *item, int depth) {
    if (depth > 16 || !PyTuple_Check(item) || PyTuple_GET_SIZE(item) != 2) goto slow;
    PyObject *kind = PyTuple_GET_ITEM(item, 0), *value = PyTuple_GET_ITEM(item, 1);
    if (same(kind, S_boolean) && PyBool_Check(value)) {
        unsigned char c = value == Py_True ? 0xFF : 0x00;
        return put_tlv(w, 0x83, &c, 1);
    }
    if ((same(kind, S_integer) || same(kind, S_unsigned)) && PyLong_CheckExact(value)) {
        int overflow = 0;
        long long v = PyLong_AsLongLongAndOverflow(value, &overflow);
        if (overflow || (v == -1 && PyErr_Occurred())) { PyErr_Clear(); goto slow; }
        if (same(kind, S_integer)) return put_int(w, 0x85, v);
        if (v < 0) goto slow;
        return put_uint(w, 0x86, (unsigned long long)v);
    }
    if (same(kind, S_float32) && PyFloat_Check(value)) {
        float f = (float)PyFloat_AS_DOUBLE(value);
        unsigned char raw[4], c[5] = {8};
        memcpy(raw, &f, 4);
        for (int i = 0; i < 4; i++) c[1 + i] = raw[3 - i];
        return put_tlv(w, 0x87, c, 5);
    }
    if (same(kind, S_float64) && PyFloat_Check(value)) {
        double d = PyFloat_AS_DOUBLE(value);
        unsigned char raw[8], c[9] = {11};
        memcpy(raw, &d, 8);
        for (int i = 0; i < 8; i++) c[1 + i] = raw[7 - i];
        return put_tlv(w, 0x87, c, 9);
    }
    if ((same(kind, S_structure) || same(kind, S_array)) && PyTuple_Check(value))
        return put_sequence(w, same(kind, S_structure) ? 0xA2 : 0xA1, value, depth);
slow:;
    PyObject *raw = PyObject_CallOneArg(reference_encoder, item);
    if (!raw) return -1;
    int rc = -1;
    if (grow(w, PyBytes_GET_SIZE(raw)) == 0) {
        memcpy(w->p + w->n, PyBytes_AS_STRING(raw), PyBytes_GET_SIZE(raw));
        w->n += PyBytes_GET_SIZE(raw);
        rc = 0;
    }
    Py_DECREF(raw);
    return rc;
}

static int put_ascii(Buf *w, int tag, PyObject *s) {
    Py_ssize_t n;
    if (!PyUnicode_Check(s) || !PyUnicode_IS_ASCII(s)) {
        PyErr_SetString(PyExc_ValueError, "GOOSE strings must be ASCII");
        return -1;
    }
    const char *c = PyUnicode_AsUTF8AndSize(s, &n);
    return c ? put_tlv(w, tag, (const unsigned char *)c, n) : -1;
}

/* The goosePdu TLV of GoosePdu's 13 field values v (borrowed, in GOOSE_PDU_FIELDS order)
 * into w; -1 with an exception set on failure, or DECLINE when the reference encoder is
 * needed (a security field). */
static int put_pdu_values(Buf *w, PyObject **v) {
    int rc = -1;
    /* fields: gocb_ref tal dat_set t st_num sq_num conf_rev all_data go_id simulation nds_com
     *         num_dat_set_entries security */
    if (v[12] != Py_None) return DECLINE;
    unsigned long long tal = PyLong_AsUnsignedLongLong(v[1]), st = PyLong_AsUnsignedLongLong(v[4]),
                       sq = PyLong_AsUnsignedLongLong(v[5]), cr = PyLong_AsUnsignedLongLong(v[6]);
    unsigned long long ne = v[11] == Py_None ? (unsigned long long)PyObject_Length(v[7])
                                             : PyLong_AsUnsignedLongLong(v[11]);
    if (PyErr_Occurred()) goto out;
    if (!PyTuple_Check(v[3]) || PyTuple_GET_SIZE(v[3]) != 3) {
        PyErr_SetString(PyExc_TypeError, "t must be a UtcTime");
        goto out;
    }
    unsigned long secs = PyLong_AsUnsignedLong(PyTuple_GET_ITEM(v[3], 0));
    unsigned long frac = PyLong_AsUnsignedLong(PyTuple_GET_ITEM(v[3], 1));
    unsigned long qual = PyLong_AsUnsignedLong(PyTuple_GET_ITEM(v[3], 2));
    if (PyErr_Occurred()) goto out;
    unsigned char t[8] = {secs >> 24, secs >> 16, secs >> 8, secs, frac >> 16, frac >> 8, frac, qual};
    int sim = PyObject_IsTrue(v[9]), nds = PyObject_IsTrue(v[10]);
    unsigned char f = 0xFF, z = 0x00;
    Buf body = {NULL, 0, 0};
    if (sim < 0 || nds < 0 || put_ascii(&body, 0x80, v[0]) || put_uint(&body, 0x81, tal) ||
        put_ascii(&body, 0x82, v[2]) || (v[8] != Py_None && put_ascii(&body, 0x83, v[8])) ||
        put_tlv(&body, 0x84, t, 8) || put_uint(&body, 0x85, st) || put_uint(&body, 0x86, sq) ||
        put_tlv(&body, 0x87, sim ? &f : &z, 1) || put_uint(&body, 0x88, cr) ||
        put_tlv(&body, 0x89, nds ? &f : &z, 1) || put_uint(&body, 0x8A, ne) ||
        put_sequence(&body, 0xAB, v[7], 0) || put_tlv(w, 0x61, body.p, body.n)) {
        PyMem_Free(body.p);
        goto out;
    }
    PyMem_Free(body.p);
    rc = 0;
out:
    return rc;
}

static int put_pdu(Buf *w, PyObject *pdu) {
    PyObject *v[13];
    int rc = -1;
    for (int i = 0; i < 13; i++) v[i] = NULL;
    for (int i = 0; i < 13; i++)
        if (!(v[i] = PyObject_GetAttr(pdu, PyTuple_GET_ITEM(PduFields, i)))) goto out;
    rc = put_pdu_values(w, v);
out:
    for (int i = 0; i < 13; i++) Py_XDECREF(v[i]);
    return rc;
}

static PyObject *bytes_of(Buf *w, int rc) {
    PyObject *result = rc == 0 ? PyBytes_FromStringAndSize((const char *)w->p, w->n)
                       : rc == DECLINE ? decline() : NULL;
    PyMem_Free(w->p);
    return result;
}

/* encode_apdu(pdu) -> bytes, or None to use the reference. */
static PyObject *encode_apdu(PyObject *self, PyObject *pdu) {
    if (!CONFIGURED()) return NULL;
    Buf w = {NULL, 0, 0};
    return bytes_of(&w, put_pdu(&w, pdu));
}

/* The whole frame around an encoded APDU (consumed), or NULL with an exception set. */
static PyObject *frame_around(Buf *apdu, const char *dst, const char *src, int appid, int vid,
                              int prio, int res1, int res2) {
    Py_ssize_t head = vid < 0 ? 22 : 26;
    PyObject *out = PyBytes_FromStringAndSize(NULL, head + apdu->n);
    if (out) {
        unsigned char *o = (unsigned char *)PyBytes_AS_STRING(out);
        memcpy(o, dst, 6);
        memcpy(o + 6, src, 6);
        unsigned char *p = o + 12;
        if (vid >= 0) {
            int tci = ((prio & 7) << 13) | (vid & 0x0FFF);
            *p++ = 0x81; *p++ = 0x00; *p++ = tci >> 8; *p++ = tci;
        }
        Py_ssize_t length = apdu->n + 8;
        unsigned char tail[10] = {0x88, 0xB8, appid >> 8, appid, length >> 8, length,
                                  res1 >> 8, res1, res2 >> 8, res2};
        memcpy(p, tail, 10);
        memcpy(p + 10, apdu->p, apdu->n);
    }
    PyMem_Free(apdu->p);
    return out;
}

/* encode_frame(pdu, dst, src, appid, vlan_id or -1, vlan_priority, reserved1, reserved2)
 * -> bytes, or None to use the reference. */
static PyObject *encode_frame(PyObject *self, PyObject *args) {
    PyObject *pdu;
    const char *dst, *src;
    Py_ssize_t dlen, slen;
    int appid, vid, prio, res1, res2;
    if (!CONFIGURED()) return NULL;
    if (!PyArg_ParseTuple(args, "Oy#y#iiiii", &pdu, &dst, &dlen, &src, &slen, &appid, &vid,
                          &prio, &res1, &res2))
        return NULL;
    if (dlen != 6 || slen != 6) {
        PyErr_SetString(PyExc_ValueError, "MAC addresses are 6 octets");
        return NULL;
    }
    Buf apdu = {NULL, 0, 0};
    int rc = put_pdu(&apdu, pdu);
    if (rc) return bytes_of(&apdu, rc);
    return frame_around(&apdu, dst, src, appid, vid, prio, res1, res2);
}

/* encode_fields(fields, dst, src, appid, vlan_id or -1, vlan_priority, reserved1, reserved2):
 * encode_frame of GoosePdu(*fields) without making the GoosePdu; None to use the reference. */
static PyObject *encode_fields(PyObject *self, PyObject *args) {
    PyObject *fields;
    const char *dst, *src;
    Py_ssize_t dlen, slen;
    int appid, vid, prio, res1, res2;
    if (!CONFIGURED()) return NULL;
    if (!PyArg_ParseTuple(args, "O!y#y#iiiii", &PyTuple_Type, &fields, &dst, &dlen, &src,
                          &slen, &appid, &vid, &prio, &res1, &res2))
        return NULL;
    if (dlen != 6 || slen != 6 || PyTuple_GET_SIZE(fields) != 13) {
        PyErr_SetString(PyExc_ValueError, "13 GoosePdu fields and 6-octet MAC addresses");
        return NULL;
    }
    Buf apdu = {NULL, 0, 0};
    int rc = put_pdu_values(&apdu, &PyTuple_GET_ITEM(fields, 0));
    if (rc) return bytes_of(&apdu, rc);
    return frame_around(&apdu, dst, src, appid, vid, prio, res1, res2);
}

/* utc_from_timestamp(ts) -> UtcTime with quality 0x0A, as UtcTime.from_timestamp(ts), which
 * answers for anything but a float in the 32-bit range of seconds. */
static PyObject *utc_from_timestamp(PyObject *self, PyObject *arg) {
    if (!CONFIGURED()) return NULL;
    double ts = PyFloat_Check(arg) ? PyFloat_AS_DOUBLE(arg) : -1.0;
    double seconds = floor(ts);
    double fraction = nearbyint((ts - seconds) * 16777216.0); /* half to even, as round() */
    if (fraction >= 16777216.0) { seconds += 1; fraction = 0; }
    if (!(seconds >= 0 && seconds <= 4294967295.0))
        return PyObject_CallMethod(UtcTimeType, "from_timestamp", "O", arg);
    PyObject *items[3] = {PyLong_FromDouble(seconds), PyLong_FromDouble(fraction),
                          PyLong_FromLong(0x0A)};
    return named_tuple(UtcTimeType, 3, items);
}


/* ---- Sampled Values ------------------------------------------------------------------- */

static unsigned long fixed(const unsigned char *b, Py_ssize_t s, Py_ssize_t n) {
    unsigned long v = 0;
    for (Py_ssize_t i = 0; i < n; i++) v = (v << 8) | b[s + i];
    return v;
}

/* One ASDU in b[pos:stop] as an SvAsdu, None, or NULL on error. Fields of the sizes
 * 9-2 gives them; refrTm, gmIdentity and anything odd go to the reference. */
static PyObject *sv_asdu(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop) {
    static const int sizes[10] = {-1, -1, 2, 4, -2, 1, 2, -1, 2, -2}; /* -2: declined */
    Py_ssize_t fs[10], fe[10];
    int seen = 0, last = -1, tag;
    while (pos < stop) {
        Py_ssize_t s, e;
        if (read_tlv(b, pos, stop, &tag, &s, &e) || tag < 0x80 || tag > 0x89) return decline();
        int idx = tag - 0x80;
        if (idx <= last || sizes[idx] == -2 || (sizes[idx] > 0 && e - s != sizes[idx]))
            return decline();
        last = idx;
        fs[idx] = s;
        fe[idx] = e;
        seen |= 1 << idx;
        pos = e;
    }
    const int required = (1 << 0) | (1 << 2) | (1 << 3) | (1 << 5) | (1 << 7);
    if ((seen & required) != required || (fe[7] - fs[7]) % 8) return decline();
    for (int f = 0; f <= 1; f++) {
        if (!(seen & (1 << f))) continue;
        for (Py_ssize_t i = fs[f]; i < fe[f]; i++) if (b[i] & 0x80) return decline();
    }
    Py_ssize_t pairs = (fe[7] - fs[7]) / 8;
    PyObject *samples = PyTuple_New(pairs);
    if (samples == NULL) return NULL;
    for (Py_ssize_t k = 0; k < pairs; k++) {
        const unsigned char *q = b + fs[7] + 8 * k;
        int32_t value = (int32_t)(((uint32_t)q[0] << 24) | (q[1] << 16) | (q[2] << 8) | q[3]);
        PyObject *pair[2] = {PyLong_FromLong(value), PyLong_FromUnsignedLong(fixed(q, 4, 4))};
        PyObject *t = NULL;
        if (pair[0] && pair[1]) t = PyTuple_Pack(2, pair[0], pair[1]);
        Py_XDECREF(pair[0]);
        Py_XDECREF(pair[1]);
        if (t == NULL) { Py_DECREF(samples); return NULL; }
        PyTuple_SET_ITEM(samples, k, t);
    }
    PyObject *none[4] = {Py_None, Py_None, Py_None, Py_None};
    for (int i = 0; i < 4; i++) Py_INCREF(Py_None);
    /* in SV_ASDU_FIELDS order */
    PyObject *values[10] = {
        ascii(b, fs[0], fe[0]), PyLong_FromUnsignedLong(fixed(b, fs[2], 2)),
        PyLong_FromUnsignedLong(fixed(b, fs[3], 4)), PyLong_FromUnsignedLong(fixed(b, fs[5], 1)),
        samples,
        (seen & (1 << 1)) ? (Py_DECREF(none[0]), ascii(b, fs[1], fe[1])) : none[0],
        none[1],
        (seen & (1 << 6)) ? (Py_DECREF(none[2]), PyLong_FromUnsignedLong(fixed(b, fs[6], 2)))
                          : none[2],
        (seen & (1 << 8)) ? (Py_DECREF(none[3]), PyLong_FromUnsignedLong(fixed(b, fs[8], 2)))
                          : none[3],
        (Py_INCREF(Py_None), Py_None)};
    return make_slots(AsduType, AsduFields, values, 10);
}

/* The ASDUs of the savPdu in b[pos:stop] as a tuple, None, or NULL on error. */
static PyObject *sv_apdu(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop) {
    PyObject *result = NULL, *list = NULL;
    int tag;
    Py_ssize_t start, end, s, e;
    unsigned long long count;
    if (read_tlv(b, pos, stop, &tag, &start, &end) || tag != 0x60 || end != stop) return decline();
    if (read_tlv(b, start, end, &tag, &s, &e) || tag != 0x80 || read_uint(b, s, e, &count) ||
        count == 0)
        return decline();
    if (read_tlv(b, e, end, &tag, &s, &e) || tag != 0xA2 || e != end) return decline();
    list = PyList_New(0);
    if (list == NULL) return NULL;
    for (pos = s; pos < e;) {
        Py_ssize_t as, ae;
        if (read_tlv(b, pos, e, &tag, &as, &ae) || tag != 0x30) { result = decline(); goto done; }
        PyObject *asdu = sv_asdu(b, as, ae);
        if (asdu == NULL || asdu == Py_None) { result = asdu; goto done; }
        int rc = PyList_Append(list, asdu);
        Py_DECREF(asdu);
        if (rc) goto done;
        pos = ae;
    }
    result = (unsigned long long)PyList_GET_SIZE(list) == count ? PyList_AsTuple(list)
                                                                : decline();
done:
    Py_DECREF(list);
    return result;
}

/* decode_sv_apdu(buf, start, stop) -> tuple of SvAsdu, or None to use the reference. */
static PyObject *decode_sv_apdu(PyObject *self, PyObject *args) {
    return decode_span(args, sv_apdu);
}

/* decode_sv_frame(frame) -> SvFrame, or None to use the reference. */
static PyObject *decode_sv_frame(PyObject *self, PyObject *arg) {
    Py_buffer view;
    if (!CONFIGURED() || PyObject_GetBuffer(arg, &view, PyBUF_SIMPLE)) return NULL;
    Py_ssize_t start, stop;
    PyObject *result = frame_header(view.buf, view.len, 0x88BA, &start, &stop);
    if (result != NULL && result != Py_None) {
        PyObject *asdus = sv_apdu(view.buf, start, stop);
        if (asdus == Py_None) { Py_DECREF(result); result = asdus; }
        else {
            PyObject *frame[3] = {result, asdus, (Py_INCREF(Py_None), Py_None)};
            result = named_tuple(SvFrameType, 3, frame);
        }
    }
    PyBuffer_Release(&view);
    return result;
}

/* ---- Supervision: SvSubscriber.supervise_reference and GooseSubscriber.supervise_reference
 * (ied/sv/subscriber.py, ied/goose/subscriber.py) are the reference --------------------------
 *
 * The same decisions in the same order, on the Python state the subscriber hands over (its
 * public by_address, the stream states, and counts_by_key, its counts by (kind, reason)),
 * for frames the C decoder produced: every frame a daemon receives passes here, often as
 * the first work after waking from idle. The stream states' fields (GooseStreamState,
 * SvStreamState) are read and written by the names below. */

static PyObject *N_sv_id, *N_smp_cnt, *N_conf_rev, *N_smp_rate, *N_config, *N_loss_timeout,
    *N_deadline, *N_stale, *S_empty;

/* Append WireEvent(kind, reason, stream, now, detail, message) and count it; steals detail. */
static int add_event(PyObject *events, PyObject *counts, PyObject *kind, PyObject *reason,
                    PyObject *stream, double now, PyObject *detail, PyObject *message) {
    if (detail == NULL) return -1;
    Py_INCREF(kind); Py_INCREF(reason); Py_INCREF(stream); Py_INCREF(message);
    PyObject *items[6] = {kind, reason, stream, PyFloat_FromDouble(now), detail, message};
    PyObject *event = named_tuple(EventType, 6, items); /* in EVENT_FIELDS order */
    if (event == NULL) return -1;
    PyObject *key = PyTuple_Pack(2, kind, reason);
    int rc = -1;
    if (key != NULL) {
        PyObject *n = PyDict_GetItemWithError(counts, key);
        long count = n == NULL ? 0 : PyLong_AsLong(n);
        PyObject *next = PyErr_Occurred() ? NULL : PyLong_FromLong(count + 1);
        if (next != NULL && PyDict_SetItem(counts, key, next) == 0 &&
            PyList_Append(events, event) == 0)
            rc = 0;
        Py_XDECREF(next);
        Py_DECREF(key);
    }
    Py_DECREF(event);
    return rc;
}

#define NO_DETAIL (Py_INCREF(S_empty), S_empty)

/* The arguments of sv_supervise and goose_supervise:
 * (by_address, counts, simulation_mode, message, now, events). */
typedef struct {
    PyObject *by_address, *counts, *message, *events;
    int simulation_mode;
    double now;
} Supervision;

static int supervision_args(PyObject *args, Supervision *a, Py_ssize_t message_size,
                            const char *need) {
    if (!CONFIGURED()) return -1;
    if (!PyArg_ParseTuple(args, "O!O!pO!dO!", &PyDict_Type, &a->by_address, &PyDict_Type,
                          &a->counts, &a->simulation_mode, &PyTuple_Type, &a->message, &a->now,
                          &PyList_Type, &a->events))
        return -1;
    PyObject *header = PyTuple_GET_SIZE(a->message) == message_size
                           ? PyTuple_GET_ITEM(a->message, 0) : NULL;
    if (header == NULL || !PyTuple_Check(header) || PyTuple_GET_SIZE(header) != HEADER_SIZE) {
        PyErr_SetString(PyExc_TypeError, need);
        return -1;
    }
    return 0;
}

/* The streams subscribed at the frame's (dst, APPID), borrowed from by_address; NULL with no
 * exception set when there are none. */
static PyObject *streams_at(PyObject *by_address, PyObject *header) {
    PyObject *dst = PyTuple_GET_ITEM(header, H_DST);
    PyObject *key = dst == Py_None ? PyBytes_FromStringAndSize("", 0) : (Py_INCREF(dst), dst);
    if (key == NULL) return NULL;
    PyObject *address = PyTuple_Pack(2, key, PyTuple_GET_ITEM(header, H_APPID));
    Py_DECREF(key);
    if (address == NULL) return NULL;
    PyObject *group = PyDict_GetItemWithError(by_address, address);
    Py_DECREF(address);
    return group;
}

/* One subscribed ASDU (the reference's loop body); 0, or -1 with an exception set. */
static int sv_asdu_supervise(PyObject *group, PyObject *counts, PyObject *message,
                             PyObject *header, PyObject *asdus, PyObject *asdu, double now,
                             PyObject *events) {
    int rc = -1;
    PyObject *sv_id = NULL, *state = NULL, *config = NULL, *got = NULL, *want = NULL,
             *last = NULL, *count = NULL, *rate = NULL, *one = NULL;
    if (!(sv_id = PyObject_GetAttr(asdu, N_sv_id))) goto out;
    state = PyDict_GetItemWithError(group, sv_id); /* borrowed */
    if (state == NULL) {
        if (PyErr_Occurred()) goto out;
        rc = add_event(events, counts, K_rejected, R_not_subscribed, sv_id, now, NO_DETAIL,
                      Py_None);
        goto out;
    }
    Py_INCREF(state);
    if (!(config = PyObject_GetAttr(state, N_config)) ||
        !(got = PyObject_GetAttr(asdu, N_conf_rev)) || !(want = PyObject_GetAttr(config, N_conf_rev)))
        goto out;
    int same = PyObject_RichCompareBool(got, want, Py_EQ);
    if (same < 0) goto out;
    if (!same) {
        rc = add_event(events, counts, K_rejected, R_conf_rev, sv_id, now, PyObject_Str(got),
                      Py_None);
        goto out;
    }
    if (!(last = PyObject_GetAttr(state, N_smp_cnt)) || !(count = PyObject_GetAttr(asdu, N_smp_cnt)))
        goto out;
    if (last != Py_None) {
        if (!(rate = PyObject_GetAttr(asdu, N_smp_rate))) goto out;
        int announced = PyObject_IsTrue(rate); /* the announced rate wins over SCL's */
        if (announced < 0) goto out;
        if (!announced) {
            Py_DECREF(rate);
            if (!(rate = PyObject_GetAttr(config, N_smp_rate))) goto out;
        }
        long long r = PyLong_AsLongLong(rate), l = PyLong_AsLongLong(last),
                  c = PyLong_AsLongLong(count);
        if (PyErr_Occurred()) goto out;
        if (r == 0) {
            PyErr_SetString(PyExc_ZeroDivisionError, "integer modulo by zero");
            goto out;
        }
        long long expected = ((l + 1) % r + r) % r;
        if (c == l) {
            rc = add_event(events, counts, K_rejected, R_duplicate, sv_id, now,
                          PyUnicode_FromFormat("smpCnt %lld", c), Py_None);
            goto out;
        }
        if (c != expected) {
            long long missing = ((c - expected) % r + r) % r;
            if (add_event(events, counts, K_gap, R_smpcnt_gap, sv_id, now,
                         PyUnicode_FromFormat("%lld samples missing before %lld", missing, c),
                         Py_None))
                goto out;
        }
    }
    if (PyObject_SetAttr(state, N_smp_cnt, count)) goto out;
    PyObject *timeout = PyObject_GetAttr(state, N_loss_timeout);
    if (timeout == NULL) goto out;
    double t = PyFloat_AsDouble(timeout);
    Py_DECREF(timeout);
    if (t == -1.0 && PyErr_Occurred()) goto out;
    PyObject *deadline = PyFloat_FromDouble(now + t);
    if (deadline == NULL) goto out;
    int set = PyObject_SetAttr(state, N_deadline, deadline);
    Py_DECREF(deadline);
    if (set) goto out;
    PyObject *stale = PyObject_GetAttr(state, N_stale);
    if (stale == NULL) goto out;
    int was_stale = PyObject_IsTrue(stale);
    Py_DECREF(stale);
    if (was_stale < 0) goto out;
    if (was_stale) {
        if (PyObject_SetAttr(state, N_stale, Py_False) ||
            add_event(events, counts, K_recovered, R_after_loss, sv_id, now, NO_DETAIL, Py_None))
            goto out;
    }
    if (PyTuple_GET_SIZE(asdus) == 1) {
        one = message;
        Py_INCREF(one);
    } else {
        PyObject *alone = PyTuple_Pack(1, asdu);
        PyObject *frame[3] = {(Py_INCREF(header), header), alone, (Py_INCREF(Py_None), Py_None)};
        one = named_tuple(SvFrameType, 3, frame);
        if (one == NULL) goto out;
    }
    rc = add_event(events, counts, K_accepted, R_sample, sv_id, now, NO_DETAIL, one);
out:
    Py_XDECREF(sv_id); Py_XDECREF(state); Py_XDECREF(config); Py_XDECREF(got);
    Py_XDECREF(want); Py_XDECREF(last); Py_XDECREF(count); Py_XDECREF(rate); Py_XDECREF(one);
    return rc;
}

/* SvSubscriber.supervise_reference on one decoded SvFrame; 0, or -1 with an exception. */
static int supervise_sv_frame(PyObject *by_address, PyObject *counts, int simulation_mode,
                              PyObject *message, double now, PyObject *events) {
    PyObject *header = PyTuple_GET_ITEM(message, 0), *asdus = PyTuple_GET_ITEM(message, 1);
    if (!PyTuple_Check(asdus)) {
        PyErr_SetString(PyExc_TypeError, "message must be an SvFrame");
        return -1;
    }
    PyObject *group = streams_at(by_address, header); /* borrowed */
    if (group == NULL) {
        if (PyErr_Occurred()) return -1;
        return add_event(events, counts, K_rejected, R_not_subscribed, Py_None, now, NO_DETAIL,
                         Py_None);
    }
    long reserved1 = PyLong_AsLong(PyTuple_GET_ITEM(header, H_RESERVED1));
    if (reserved1 == -1 && PyErr_Occurred()) return -1;
    if ((reserved1 & 0x8000) && !simulation_mode)
        return add_event(events, counts, K_rejected, R_simulation, Py_None, now, NO_DETAIL,
                         Py_None);
    Py_INCREF(group);
    for (Py_ssize_t i = 0; i < PyTuple_GET_SIZE(asdus); i++) {
        if (sv_asdu_supervise(group, counts, message, header, asdus, PyTuple_GET_ITEM(asdus, i),
                              now, events)) {
            Py_DECREF(group);
            return -1;
        }
    }
    Py_DECREF(group);
    return 0;
}

/* sv_supervise(by_address, counts, simulation_mode, message, now, events) -> True */
static PyObject *sv_supervise(PyObject *self, PyObject *args) {
    Supervision a;
    if (supervision_args(args, &a, 3, "message must be an SvFrame")) return NULL;
    if (supervise_sv_frame(a.by_address, a.counts, a.simulation_mode, a.message, a.now,
                           a.events))
        return NULL;
    Py_RETURN_TRUE;
}

/* ---- A relay's at-rest sample: SvSubscriber.receive + RelayNode._on_sv are the reference ----
 *
 * rest_taker(state, counts, simulation_mode, gate, stream[, check]) -> RestTaker;
 * taker(frame) -> True or None. `stream` is the relay's subscription as bytes: dst MAC (6),
 * APPID (2), confRev (4, all big-endian), then the svID; `state` its SvStreamState in the
 * subscriber, `counts` the subscriber's counts_by_key, `gate` the relay's SampleGate (whose
 * slots, named below, it reads and writes). The frame is read in place, with the rules of
 * sv_asdu. Only when it carries exactly one ASDU of that stream, in sequence (the next
 * smpCnt, stream not lost), of good quality, at or below `gate.pickup_a` (a float while the
 * machine is idle, no group pending, the current not lost) does anything happen: the
 * subscriber's state and count move as for an accepted sample, the gate's sample clock and
 * current as _on_sv moves them, the progress mark is written, and the answer is True.
 * Otherwise nothing is touched and the answer is None: the reference takes the frame.
 * A stream whose config requires security is taken only with `check`, the reference's tag
 * check (check(frame) -> None when the tag is valid, else its reason), called on a
 * frame just before it would be taken: one it refuses goes to the reference, which rejects
 * it with that reason. Without `check` there is no taker for such a stream (None). */
static PyObject *N_samples_seen, *N_last, *N_time, *N_current, *N_unsynced, *N_mark,
    *N_pickup_a, *N_channel, *N_rate, *N_clock_rate;

static int set_new(PyObject *obj, PyObject *name, PyObject *value) { /* steals value */
    if (value == NULL) return -1;
    int rc = PyObject_SetAttr(obj, name, value);
    Py_DECREF(value);
    return rc;
}

/* An attribute as a C number; -1 with an exception on error, 1 when it is None. */
static int attr_double(PyObject *obj, PyObject *name, double *out) {
    PyObject *v = PyObject_GetAttr(obj, name);
    if (v == NULL) return -1;
    int none = v == Py_None;
    if (!none) *out = PyFloat_AsDouble(v);
    Py_DECREF(v);
    return none ? 1 : (PyErr_Occurred() ? -1 : 0);
}

/* Where one well-formed ASDU's fields are, by the rules of sv_asdu; -1 where it would fall
 * back. fs/fe: content of field tag 0x80 + i. */
static int sv_asdu_fields(const unsigned char *b, Py_ssize_t pos, Py_ssize_t stop, int *seen,
                          Py_ssize_t *fs, Py_ssize_t *fe) {
    static const int sizes[10] = {-1, -1, 2, 4, -2, 1, 2, -1, 2, -2};
    int last = -1, tag;
    *seen = 0;
    while (pos < stop) {
        Py_ssize_t s, e;
        if (read_tlv(b, pos, stop, &tag, &s, &e) || tag < 0x80 || tag > 0x89) return -1;
        int idx = tag - 0x80;
        if (idx <= last || sizes[idx] == -2 || (sizes[idx] > 0 && e - s != sizes[idx])) return -1;
        last = idx;
        fs[idx] = s;
        fe[idx] = e;
        *seen |= 1 << idx;
        pos = e;
    }
    const int required = (1 << 0) | (1 << 2) | (1 << 3) | (1 << 5) | (1 << 7);
    if ((*seen & required) != required || (fe[7] - fs[7]) % 8) return -1;
    for (int f = 0; f <= 1; f++) {
        if (!(*seen & (1 << f))) continue;
        for (Py_ssize_t i = fs[f]; i < fe[f]; i++) if (b[i] & 0x80) return -1;
    }
    return 0;
}

/* 0: taken, DECLINE: for the reference, -1: error. */
static int rest_sample(const unsigned char *b, Py_ssize_t len, const unsigned char *want,
                       Py_ssize_t want_len, PyObject *state, PyObject *counts,
                       int simulation_mode, double now, PyObject *gate, PyObject *frame,
                       PyObject *check) {
    Py_ssize_t p = 12, start, stop, s, e, as, ae;
    int tag;
    if (want_len < 12 || len < 14 || memcmp(b, want, 6)) return DECLINE;
    if (b[12] == 0x81 && b[13] == 0x00) p = 16;
    if (len < p + 10 || b[p] != 0x88 || b[p + 1] != 0xBA || memcmp(b + p + 2, want + 6, 2))
        return DECLINE;
    Py_ssize_t length = (b[p + 4] << 8) | b[p + 5];
    start = p + 10;
    stop = p + 2 + length;
    if (length < 8 || stop > len) return DECLINE;
    if ((b[p + 6] & 0x80) && !simulation_mode) return DECLINE;  /* the reference rejects it */
    unsigned long long count;
    if (read_tlv(b, start, stop, &tag, &s, &e) || tag != 0x60 || e != stop) return DECLINE;
    Py_ssize_t end = e;
    if (read_tlv(b, s, end, &tag, &s, &e) || tag != 0x80 || read_uint(b, s, e, &count) ||
        count != 1)
        return DECLINE;
    if (read_tlv(b, e, end, &tag, &s, &e) || tag != 0xA2 || e != end) return DECLINE;
    if (read_tlv(b, s, e, &tag, &as, &ae) || tag != 0x30 || ae != e) return DECLINE;
    int seen;
    Py_ssize_t fs[10], fe[10];
    if (sv_asdu_fields(b, as, ae, &seen, fs, fe)) return DECLINE;
    if (fe[0] - fs[0] != want_len - 12 || memcmp(b + fs[0], want + 12, want_len - 12))
        return DECLINE;
    if (memcmp(b + fs[3], want + 8, 4)) return DECLINE;          /* confRev */
    long smp_cnt = (long)fixed(b, fs[2], 2);
    long announced = (seen & (1 << 6)) ? (long)fixed(b, fs[6], 2) : 0;
    /* the gate: at rest, this channel, good quality, not above pickup */
    double pickup, rate_cfg, loss_timeout, last, seen_count;
    int rc;
    if ((rc = attr_double(gate, N_pickup_a, &pickup)) != 0) return rc < 0 ? -1 : DECLINE;
    double channel_d;
    if (attr_double(gate, N_channel, &channel_d)) return -1;
    Py_ssize_t channel = (Py_ssize_t)channel_d, pairs = (fe[7] - fs[7]) / 8;
    if (channel < 0 || channel >= pairs) return DECLINE;
    const unsigned char *q = b + fs[7] + 8 * channel;
    int32_t value = (int32_t)(((uint32_t)q[0] << 24) | (q[1] << 16) | (q[2] << 8) | q[3]);
    if (fixed(q, 4, 4) & 0x3) return DECLINE;                    /* QUALITY_VALIDITY_MASK */
    double current = (double)value * 0.001;                      /* value * MILLIAMPS */
    if (current > pickup) return DECLINE;
    /* the stream: heard, not lost, and this is the next smpCnt */
    PyObject *stale = PyObject_GetAttr(state, N_stale);
    if (stale == NULL) return -1;
    int is_stale = PyObject_IsTrue(stale);
    Py_DECREF(stale);
    if (is_stale) return is_stale < 0 ? -1 : DECLINE;
    if ((rc = attr_double(state, N_smp_cnt, &last)) != 0) return rc < 0 ? -1 : DECLINE;
    if (attr_double(gate, N_rate, &rate_cfg)) return -1;
    long rate = announced ? announced : (long)rate_cfg;           /* smpRate or SCL's */
    if (rate <= 0 || smp_cnt != ((long)last + 1) % rate) return DECLINE;
    if (attr_double(state, N_loss_timeout, &loss_timeout) ||
        attr_double(gate, N_samples_seen, &seen_count))
        return -1;
    if (check != NULL) {                                          /* the IEC 62351-6 tag */
        PyObject *reason = PyObject_CallOneArg(check, frame);
        if (reason == NULL) return -1;
        int valid = reason == Py_None;
        Py_DECREF(reason);
        if (!valid) return DECLINE;
    }
    /* taken: the subscriber's bookkeeping, then the relay's, then the mark */
    PyObject *cnt = PyLong_FromLong(smp_cnt);
    if (cnt == NULL) return -1;
    PyObject *n = PyDict_GetItemWithError(counts, KEY_accepted_sample);
    long so_far = n == NULL ? 0 : PyLong_AsLong(n);
    PyObject *next = PyErr_Occurred() ? NULL : PyLong_FromLong(so_far + 1);
    if (next == NULL) { Py_DECREF(cnt); return -1; }
    long long samples = (long long)seen_count;
    double last_gate, clock_d;
    int gate_none = attr_double(gate, N_last, &last_gate);
    if (gate_none < 0 || PyErr_Occurred()) { Py_DECREF(cnt); Py_DECREF(next); return -1; }
    int clock_none = attr_double(gate, N_clock_rate, &clock_d);
    if (clock_none < 0) { Py_DECREF(cnt); Py_DECREF(next); return -1; }
    /* the clock keeps the rate of its first sample: a damaged smpRate never turns it back */
    long clock = clock_none ? rate : (long)clock_d;
    if (!gate_none) {
        long long step = (((long long)smp_cnt - (long long)last_gate) % clock + clock) % clock;
        samples += step ? step : clock;
    } else {
        samples = smp_cnt;  /* the clock starts at the first sample's instant */
    }
    int bad = PyObject_SetAttr(state, N_smp_cnt, cnt) ||
              set_new(state, N_deadline, PyFloat_FromDouble(now + loss_timeout)) ||
              PyDict_SetItem(counts, KEY_accepted_sample, next) < 0 ||
              set_new(gate, N_samples_seen, PyLong_FromLongLong(samples)) ||
              PyObject_SetAttr(gate, N_last, cnt) ||
              (clock_none && set_new(gate, N_clock_rate, PyLong_FromLong(clock))) ||
              set_new(gate, N_time, PyFloat_FromDouble((double)samples / (double)clock)) ||
              set_new(gate, N_current, PyFloat_FromDouble(current)) ||
              PyObject_SetAttr(gate, N_unsynced, Py_True);
    Py_DECREF(cnt);
    Py_DECREF(next);
    if (bad) return -1;
    PyObject *mark = PyObject_GetAttr(gate, N_mark);
    if (mark == NULL) return -1;
    if (mark != Py_None) {
        Py_buffer view;
        if (PyObject_GetBuffer(mark, &view, PyBUF_WRITABLE)) { Py_DECREF(mark); return -1; }
        if (view.len >= 4)
            __atomic_store_n((uint32_t *)view.buf, (uint32_t)(smp_cnt + 1), __ATOMIC_RELEASE);
        PyBuffer_Release(&view);
    }
    Py_DECREF(mark);
    return 0;
}

static PyObject *N_now;

/* A RestTaker holds the relay's constant arguments; called with a frame, it reads `now`
 * from the gate (the wake-up's clock reading). ring_recv's absorb. */
typedef struct {
    PyObject_HEAD
    PyObject *state, *counts, *gate, *stream, *check;  /* check: NULL for a plain stream */
    int simulation_mode;
} RestTaker;

static void rest_taker_dealloc(RestTaker *t) {
    Py_XDECREF(t->state); Py_XDECREF(t->counts); Py_XDECREF(t->gate); Py_XDECREF(t->stream);
    Py_XDECREF(t->check);
    Py_TYPE(t)->tp_free((PyObject *)t);
}

static PyObject *rest_taker_call(RestTaker *t, PyObject *args, PyObject *kw) {
    PyObject *frame;
    if (!PyArg_ParseTuple(args, "O", &frame)) return NULL;
    double now;
    if (attr_double(t->gate, N_now, &now)) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_TypeError, "gate.now is not set");
        return NULL;
    }
    Py_buffer f, w;
    if (PyObject_GetBuffer(frame, &f, PyBUF_SIMPLE)) return NULL;
    if (PyObject_GetBuffer(t->stream, &w, PyBUF_SIMPLE)) { PyBuffer_Release(&f); return NULL; }
    int rc = rest_sample(f.buf, f.len, w.buf, w.len, t->state, t->counts, t->simulation_mode,
                         now, t->gate, frame, t->check);
    PyBuffer_Release(&f);
    PyBuffer_Release(&w);
    if (rc < 0) return NULL;
    if (rc == DECLINE) return decline();
    Py_RETURN_TRUE;
}

static PyTypeObject RestTakerType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "ied._fastgoose.RestTaker",
    .tp_basicsize = sizeof(RestTaker),
    .tp_dealloc = (destructor)rest_taker_dealloc,
    .tp_call = (ternaryfunc)rest_taker_call,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "A relay's at-rest sample taker: call it with a frame.",
};

/* rest_taker(state, counts, simulation_mode, gate, stream[, check]) -> RestTaker, or None
 * (declined) for a stream whose config requires security when no `check` is given: the
 * taker reads nothing past Length, where the IEC 62351-6 tag is. */
static PyObject *rest_taker(PyObject *self, PyObject *args) {
    PyObject *state, *counts, *gate, *stream, *check = Py_None;
    int simulation_mode;
    if (!CONFIGURED()) return NULL;
    if (!PyArg_ParseTuple(args, "OO!pOO!|O", &state, &PyDict_Type, &counts, &simulation_mode,
                          &gate, &PyBytes_Type, &stream, &check))
        return NULL;
    PyObject *config = PyObject_GetAttrString(state, "config");
    if (config == NULL) return NULL;
    PyObject *secured = PyObject_GetAttrString(config, "security_required");
    Py_DECREF(config);
    if (secured == NULL) return NULL;
    int must_verify = PyObject_IsTrue(secured);
    Py_DECREF(secured);
    if (must_verify < 0) return NULL;
    if (must_verify && check == Py_None) return decline();
    RestTaker *t = PyObject_New(RestTaker, &RestTakerType);
    if (t == NULL) return NULL;
    Py_INCREF(state); Py_INCREF(counts); Py_INCREF(gate); Py_INCREF(stream);
    t->state = state; t->counts = counts; t->gate = gate; t->stream = stream;
    t->check = check == Py_None ? NULL : check;  /* the caller gives one for a secured stream */
    Py_XINCREF(t->check);
    t->simulation_mode = simulation_mode;
    return (PyObject *)t;
}

/* ---- The TPACKET_V2 receive ring: RawLink.take_reference (ied/link/raw.py) is the reference
 *
 * ring_recv(ring, slot, slot_size, ring_size[, absorb[, until_ns]]) -> (next_slot, frame or None)
 * The next whole frame the kernel has handed over, with the 802.1Q tag the kernel stripped
 * put back, and its slot handed back; frames longer than a slot are skipped. With `absorb`
 * (None: none), every frame is offered to absorb(frame) first, and one it takes (True) is
 * not returned: a relay's at-rest samples go from the ring to its RestTaker without a Python
 * frame between. With `until_ns` (>= 0), a frame the kernel stamped at or after it is left
 * in the ring, and None returned: a relay takes its two rings' frames in arrival order. */
/* The ring's next frame for the caller, as ring_recv says: *frame a new bytes object, or
 * None (empty, or the next frame stamped at or after until_ns), or NULL on an error; *slot
 * moves past every frame handed back. */
static void ring_take(unsigned char *base, Py_ssize_t *slot_at, Py_ssize_t slot_size,
                      Py_ssize_t ring_size, PyObject *absorb, long long until_ns,
                      PyObject **frame_out) {
    Py_ssize_t slot = *slot_at;
    PyObject *frame = NULL;
    for (;;) {
        struct tpacket2_hdr *h = (struct tpacket2_hdr *)(base + slot);
        uint32_t status = __atomic_load_n(&h->tp_status, __ATOMIC_ACQUIRE);
        if (!(status & TP_STATUS_USER)) { frame = (Py_INCREF(Py_None), Py_None); break; }
        if (until_ns >= 0 && (long long)h->tp_sec * 1000000000LL + h->tp_nsec >= until_ns) {
            frame = (Py_INCREF(Py_None), Py_None);  /* arrived at or after: left for after */
            break;
        }
        uint32_t len = h->tp_len, snap = h->tp_snaplen;
        Py_ssize_t start = h->tp_mac;
        int ok = snap == len && start + (Py_ssize_t)snap <= slot_size && snap >= 12;
        if (ok) {
            if (status & TP_STATUS_VLAN_VALID) {
                uint16_t tpid = (status & TP_STATUS_VLAN_TPID_VALID) ? h->tp_vlan_tpid : 0x8100;
                frame = PyBytes_FromStringAndSize(NULL, (Py_ssize_t)snap + 4);
                if (frame != NULL) {
                    unsigned char *o = (unsigned char *)PyBytes_AS_STRING(frame);
                    const unsigned char *in = base + slot + start;
                    memcpy(o, in, 12);
                    o[12] = tpid >> 8; o[13] = tpid & 0xFF;
                    o[14] = h->tp_vlan_tci >> 8; o[15] = h->tp_vlan_tci & 0xFF;
                    memcpy(o + 16, in + 12, snap - 12);
                }
            } else {
                frame = PyBytes_FromStringAndSize((const char *)base + slot + start, snap);
            }
        }
        __atomic_store_n(&h->tp_status, TP_STATUS_KERNEL, __ATOMIC_RELEASE);
        slot += slot_size;
        if (slot >= ring_size) slot = 0;
        if (ok && frame != NULL && absorb != NULL) {
            PyObject *taken = PyObject_CallOneArg(absorb, frame);
            int yes = taken == NULL ? -1 : PyObject_IsTrue(taken);
            Py_XDECREF(taken);
            if (yes) Py_CLEAR(frame);
            if (yes > 0) continue;    /* taken: the next one */
            if (yes < 0) break;       /* absorb raised */
        }
        if (ok || frame != NULL) break;  /* a frame, or an error to raise */
    }
    *slot_at = slot;
    *frame_out = frame;
}

static int ring_checked(PyObject *ring, Py_buffer *view, Py_ssize_t slot, Py_ssize_t slot_size,
                        Py_ssize_t ring_size) {
    if (PyObject_GetBuffer(ring, view, PyBUF_WRITABLE)) return -1;
    if (slot_size < (Py_ssize_t)sizeof(struct tpacket2_hdr) || ring_size > view->len ||
        slot < 0 || slot + slot_size > ring_size) {
        PyBuffer_Release(view);
        PyErr_SetString(PyExc_ValueError, "slot outside the ring");
        return -1;
    }
    return 0;
}

static PyObject *ring_recv(PyObject *self, PyObject *args) {
    PyObject *ring, *absorb = NULL;
    Py_ssize_t slot, slot_size, ring_size;
    long long until_ns = -1;
    if (!PyArg_ParseTuple(args, "Onnn|OL", &ring, &slot, &slot_size, &ring_size, &absorb,
                          &until_ns))
        return NULL;
    if (absorb == Py_None) absorb = NULL;
    Py_buffer view;
    if (ring_checked(ring, &view, slot, slot_size, ring_size)) return NULL;
    PyObject *frame;
    ring_take(view.buf, &slot, slot_size, ring_size, absorb, until_ns, &frame);
    PyBuffer_Release(&view);
    if (frame == NULL) return NULL;
    return Py_BuildValue("(nN)", slot, frame);
}

/* When the kernel stamped the frame waiting in `slot` of a ring (ns), or -1 when none is. */
static long long ring_head_ns(const unsigned char *base, Py_ssize_t slot) {
    const struct tpacket2_hdr *h = (const struct tpacket2_hdr *)(base + slot);
    if (!(__atomic_load_n(&h->tp_status, __ATOMIC_ACQUIRE) & TP_STATUS_USER)) return -1;
    return (long long)h->tp_sec * 1000000000LL + h->tp_nsec;
}

#define RELOOKS 64 /* frames that came after a look: look again this often, then say empty */

/* ring_recv_before(ring, slot, slot_size, ring_size, other, other_slot, other_slot_size,
 *                  other_ring_size, absorb) -> (next_slot, frame, True or None)
 * RawLink.recv_before (ied/link/raw.py) is the reference: this ring's next frame `absorb`
 * does not take that the kernel stamped before the other ring's next frame (before now,
 * when the other is empty); True when the other ring's frame came first; None when neither
 * ring has a frame. A relay takes its SV and GOOSE rings in arrival order with it. */
static PyObject *ring_recv_before(PyObject *self, PyObject *args) {
    PyObject *ring, *other, *absorb;
    Py_ssize_t slot, slot_size, ring_size, other_slot, other_slot_size, other_ring_size;
    if (!PyArg_ParseTuple(args, "OnnnOnnnO", &ring, &slot, &slot_size, &ring_size, &other,
                          &other_slot, &other_slot_size, &other_ring_size, &absorb))
        return NULL;
    if (absorb == Py_None) absorb = NULL;
    Py_buffer view, other_view;
    if (ring_checked(ring, &view, slot, slot_size, ring_size)) return NULL;
    if (ring_checked(other, &other_view, other_slot, other_slot_size, other_ring_size)) {
        PyBuffer_Release(&view);
        return NULL;
    }
    PyObject *frame = NULL;
    for (int look = 0; look < RELOOKS; look++) {
        /* the stamp first: a frame of the other ring that comes after this look is later */
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        long long looked = (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
        long long other_at = ring_head_ns(other_view.buf, other_slot);
        ring_take(view.buf, &slot, slot_size, ring_size, absorb,
                  other_at >= 0 ? other_at : looked, &frame);
        if (frame != Py_None) break;  /* a frame, or an error */
        if (other_at >= 0) { Py_DECREF(frame); frame = (Py_INCREF(Py_True), Py_True); break; }
        if (ring_head_ns(view.buf, slot) < 0) break;  /* both empty */
        Py_CLEAR(frame);  /* frames that came after the look: look again */
    }
    PyBuffer_Release(&other_view);
    PyBuffer_Release(&view);
    if (frame == NULL) {
        if (PyErr_Occurred()) return NULL;
        frame = (Py_INCREF(Py_None), Py_None);  /* still coming after RELOOKS looks */
    }
    return Py_BuildValue("(nN)", slot, frame);
}

/* ---- The fleet clock: FleetClock (ied/runtime/pacing.py) is the reference -----------------
 *
 * fleet_clock(board_map, clock, attach_every, look_every, max_hold) -> a callable that
 * returns FleetClock's value for the same wall readings: `board_map` is the clock's
 * _BoardMap (refreshed from Python at its look times only), `clock` None for the monotonic
 * clock or a callable for a test's. A relay reads it at every wake-up: in C, no Python frame. */
static PyObject *N_refresh, *N_view;

typedef struct {
    PyObject_HEAD
    PyObject *board_map, *clock, *view;   /* view: the board's mmap, or NULL */
    double attach_every, look_every, max_hold;
    double next_look, wall, simulated, value;
    int has_simulated;
} FleetTime;

static void fleet_time_dealloc(FleetTime *c) {
    Py_XDECREF(c->board_map); Py_XDECREF(c->clock); Py_XDECREF(c->view);
    Py_TYPE(c)->tp_free((PyObject *)c);
}

static int fleet_wall(FleetTime *c, double *wall) {
    if (c->clock == NULL) {
        struct timespec ts;
        clock_gettime(CLOCK_MONOTONIC, &ts);
        *wall = (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
        return 0;
    }
    PyObject *t = PyObject_CallNoArgs(c->clock);
    if (t == NULL) return -1;
    *wall = PyFloat_AsDouble(t);
    Py_DECREF(t);
    return *wall == -1.0 && PyErr_Occurred() ? -1 : 0;
}

static int fleet_look(FleetTime *c, double wall) {
    PyObject *done = PyObject_CallMethodNoArgs(c->board_map, N_refresh);
    if (done == NULL) return -1;
    Py_DECREF(done);
    PyObject *view = PyObject_GetAttr(c->board_map, N_view);
    if (view == NULL) return -1;
    Py_CLEAR(c->view);
    if (view != Py_None) c->view = view; else Py_DECREF(view);
    c->next_look = wall + (c->view != NULL ? c->attach_every : c->look_every);
    return 0;
}

static PyObject *fleet_time_call(FleetTime *c, PyObject *args, PyObject *kw) {
    double wall;
    if (fleet_wall(c, &wall)) return NULL;
    if (wall >= c->next_look && fleet_look(c, wall)) return NULL;
    int simulated_now = 0;
    double simulated = 0.0;
    Py_buffer b;
    if (c->view != NULL && PyObject_GetBuffer(c->view, &b, PyBUF_SIMPLE) == 0) {
        if (b.len >= 32) {
            /* The simulator's time now, as FleetClock reads it: a seqlock of u64 sequence,
             * then f64 model time, monotonic time sent, period. */
            const uint64_t *words = b.buf;
            const double *reals = b.buf;
            double model = 0.0, sent_at = 0.0, period = 0.0;
            for (int i = 0; i < 1000; i++) {  /* a writer that died mid-write: odd for ever */
                uint64_t seq = __atomic_load_n(&words[0], __ATOMIC_ACQUIRE);
                model = reals[1]; sent_at = reals[2]; period = reals[3];
                __atomic_thread_fence(__ATOMIC_ACQUIRE);
                if (!(seq & 1) && __atomic_load_n(&words[0], __ATOMIC_RELAXED) == seq) break;
            }
            if (period > 0.0 && wall - sent_at <= c->max_hold) {
                double since = wall - sent_at;
                simulated = model + (since < 0.0 ? 0.0 : since < period ? since : period);
                simulated_now = 1;
            }
        }
        PyBuffer_Release(&b);
    } else if (c->view != NULL) {
        PyErr_Clear();        /* unmapped under us: no board until the next look */
        Py_CLEAR(c->view);
        c->next_look = wall;
    }
    double step = wall - c->wall;
    if (simulated_now && c->has_simulated && simulated - c->simulated < step)
        step = simulated - c->simulated;
    if (step > 0.0) c->value += step;
    c->wall = wall;
    c->simulated = simulated;
    c->has_simulated = simulated_now;
    return PyFloat_FromDouble(c->value);
}

static PyTypeObject FleetTimeType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "ied._fastgoose.FleetTime",
    .tp_basicsize = sizeof(FleetTime),
    .tp_dealloc = (destructor)fleet_time_dealloc,
    .tp_call = (ternaryfunc)fleet_time_call,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "A relay's fleet clock: call it for the time now.",
};

static PyObject *fleet_clock(PyObject *self, PyObject *args) {
    PyObject *board_map, *clock;
    double attach_every, look_every, max_hold;
    if (!PyArg_ParseTuple(args, "OOddd", &board_map, &clock, &attach_every, &look_every,
                          &max_hold))
        return NULL;
    FleetTime *c = PyObject_New(FleetTime, &FleetTimeType);
    if (c == NULL) return NULL;
    c->board_map = Py_NewRef(board_map);
    c->clock = clock == Py_None ? NULL : Py_NewRef(clock);
    c->view = NULL;
    c->attach_every = attach_every; c->look_every = look_every; c->max_hold = max_hold;
    c->next_look = 0.0;
    c->has_simulated = 0; c->simulated = 0.0;
    if (fleet_wall(c, &c->wall)) { Py_DECREF(c); return NULL; }
    c->value = c->wall;
    return (PyObject *)c;
}

/* ---- Sending a batch: RawLink.send in a loop is the reference -----------------------------
 *
 * send_many(fd, frames) -> None: every frame of the list on the bound packet socket, in
 * order, with sendmmsg (a merging unit per frame: one syscall per sample, not fourteen). */
#define SEND_BATCH 64
static PyObject *send_many(PyObject *self, PyObject *args) {
    int fd;
    PyObject *frames;
    if (!PyArg_ParseTuple(args, "iO!", &fd, &PyList_Type, &frames)) return NULL;
    Py_ssize_t total = PyList_GET_SIZE(frames);
    for (Py_ssize_t done = 0; done < total;) {
        Py_ssize_t n = total - done < SEND_BATCH ? total - done : SEND_BATCH;
        struct mmsghdr msgs[SEND_BATCH];
        struct iovec iov[SEND_BATCH];
        Py_buffer views[SEND_BATCH];
        Py_ssize_t held = 0;
        memset(msgs, 0, sizeof(struct mmsghdr) * (size_t)n);
        for (; held < n; held++) {
            if (PyObject_GetBuffer(PyList_GET_ITEM(frames, done + held), &views[held],
                                   PyBUF_SIMPLE))
                break;
            iov[held].iov_base = views[held].buf;
            iov[held].iov_len = (size_t)views[held].len;
            msgs[held].msg_hdr.msg_iov = &iov[held];
            msgs[held].msg_hdr.msg_iovlen = 1;
        }
        int sent = 0, err = 0;
        if (held == n) {
            Py_BEGIN_ALLOW_THREADS
            while (sent < n) {
                int rc = sendmmsg(fd, msgs + sent, (unsigned int)(n - sent), 0);
                if (rc < 0) {
                    if (errno == EINTR) continue;
                    err = errno;
                    break;
                }
                sent += rc;
            }
            Py_END_ALLOW_THREADS
        }
        for (Py_ssize_t i = 0; i < held; i++) PyBuffer_Release(&views[i]);
        if (held != n) return NULL;
        if (err) {
            errno = err;
            return PyErr_SetFromErrno(PyExc_OSError);
        }
        done += n;
    }
    Py_RETURN_NONE;
}

static PyObject *N_gocb_ref, *N_dat_set, *N_t, *N_st_num, *N_sq_num, *N_simulation,
    *N_tal, *N_num_entries, *N_entries;

#define COUNTER_CYCLE 0xFFFFFFFFLL /* counters run 1..2^32-1 and wrap to 1 */

static long long ahead(long long last, long long value) {
    return ((value - last) % COUNTER_CYCLE + COUNTER_CYCLE) % COUNTER_CYCLE;
}

/* An int attribute as long long; DECLINE when it does not fit (the reference decides). */
static int attr_ll(PyObject *obj, PyObject *name, long long *out, int *none) {
    PyObject *v = PyObject_GetAttr(obj, name);
    if (v == NULL) return -1;
    if (v == Py_None && none != NULL) { *none = 1; Py_DECREF(v); return 0; }
    int overflow = 0;
    *out = PyLong_AsLongLongAndOverflow(v, &overflow);
    Py_DECREF(v);
    if (*out == -1 && PyErr_Occurred()) return -1;
    return overflow ? DECLINE : 0;
}

/* Compare attribute a of x with attribute b of y: 1 equal, 0 not, -1 error. */
static int attrs_equal(PyObject *x, PyObject *a, PyObject *y, PyObject *b, PyObject **left) {
    PyObject *l = PyObject_GetAttr(x, a), *r = l ? PyObject_GetAttr(y, b) : NULL;
    int eq = r ? PyObject_RichCompareBool(l, r, Py_EQ) : -1;
    Py_XDECREF(r);
    if (left != NULL && eq == 0) *left = l; else Py_XDECREF(l);
    return eq;
}

/* goose_supervise(by_address, counts, simulation_mode, message, now, events) -> True, or
 * None before any effect when a counter does not fit 64 bits (the reference decides). */
static PyObject *goose_supervise(PyObject *self, PyObject *args) {
    Supervision a;
    if (supervision_args(args, &a, 2, "message must be a GooseFrame")) return NULL;
    PyObject *counts = a.counts, *message = a.message, *events = a.events;
    double now = a.now;
    PyObject *header = PyTuple_GET_ITEM(message, 0), *pdu = PyTuple_GET_ITEM(message, 1);
    PyObject *result = NULL, *ref = NULL, *state = NULL, *config = NULL, *detail_obj = NULL,
             *tobj = NULL, *stale = NULL;
    PyObject *group = streams_at(a.by_address, header); /* borrowed */
    if (group == NULL) {
        if (PyErr_Occurred()) goto out;
        if (add_event(events, counts, K_rejected, R_not_subscribed, Py_None, now, NO_DETAIL,
                      Py_None) == 0)
            result = Py_True;
        goto out;
    }
    if (!(ref = PyObject_GetAttr(pdu, N_gocb_ref))) goto out;
    state = PyDict_GetItemWithError(group, ref);
    if (state == NULL) {
        if (PyErr_Occurred()) goto out;
        if (add_event(events, counts, K_rejected, R_not_subscribed, ref, now, NO_DETAIL,
                      Py_None) == 0)
            result = Py_True;
        goto out;
    }
    Py_INCREF(state);
    if (!(config = PyObject_GetAttr(state, N_config))) goto out;
    /* numbers first: nothing happens unless all fit, so the reference can take over */
    long long st, sq, tal, last_st = 0, last_sq = 0;
    int fits, no_last = 0;
    if ((fits = attr_ll(pdu, N_st_num, &st, NULL)) || (fits = attr_ll(pdu, N_sq_num, &sq, NULL)) ||
        (fits = attr_ll(pdu, N_tal, &tal, NULL)) ||
        (fits = attr_ll(state, N_st_num, &last_st, &no_last)) ||
        (fits = attr_ll(state, N_sq_num, &last_sq, NULL))) {
        if (fits == DECLINE) result = Py_None;
        goto out;
    }
    PyObject *sim = PyObject_GetAttr(pdu, N_simulation);
    if (sim == NULL) goto out;
    int simulated = PyObject_IsTrue(sim);
    Py_DECREF(sim);
    if (simulated < 0) goto out;
    long reserved1 = PyLong_AsLong(PyTuple_GET_ITEM(header, H_RESERVED1));
    if (reserved1 == -1 && PyErr_Occurred()) goto out;
    if ((simulated || (reserved1 & 0x8000)) && !a.simulation_mode) {
        if (add_event(events, counts, K_rejected, R_simulation, ref, now, NO_DETAIL, Py_None) == 0)
            result = Py_True;
        goto out;
    }
    int eq = attrs_equal(pdu, N_dat_set, config, N_dat_set, &detail_obj);
    if (eq < 0) goto out;
    if (!eq) { /* detail: the datSet received */
        if (add_event(events, counts, K_rejected, R_dat_set, ref, now, detail_obj, Py_None) == 0)
            result = Py_True;
        detail_obj = NULL;
        goto out;
    }
    eq = attrs_equal(pdu, N_conf_rev, config, N_conf_rev, &detail_obj);
    if (eq < 0) goto out;
    if (!eq) {
        PyObject *text = PyObject_Str(detail_obj);
        Py_CLEAR(detail_obj);
        if (add_event(events, counts, K_rejected, R_conf_rev, ref, now, text, Py_None) == 0)
            result = Py_True;
        goto out;
    }
    PyObject *expected_entries = PyObject_GetAttr(config, N_num_entries);
    if (expected_entries == NULL) goto out;
    if (expected_entries != Py_None) {
        PyObject *entries = PyObject_GetAttr(pdu, N_entries);
        eq = entries ? PyObject_RichCompareBool(entries, expected_entries, Py_EQ) : -1;
        Py_DECREF(expected_entries);
        if (eq <= 0) {
            PyObject *text = eq == 0 ? PyObject_Str(entries) : NULL;
            Py_XDECREF(entries);
            if (eq == 0 && add_event(events, counts, K_rejected, R_entries, ref, now, text,
                                     Py_None) == 0)
                result = Py_True;
            goto out;
        }
        Py_DECREF(entries);
    } else {
        Py_DECREF(expected_entries);
    }
    if (!(tobj = PyObject_GetAttr(pdu, N_t))) goto out;
    if (!PyTuple_Check(tobj) || PyTuple_GET_SIZE(tobj) != 3) {
        PyErr_SetString(PyExc_TypeError, "t must be a UtcTime");
        goto out;
    }
    double secs = PyLong_AsDouble(PyTuple_GET_ITEM(tobj, 0));
    double frac = PyLong_AsDouble(PyTuple_GET_ITEM(tobj, 1));
    if (PyErr_Occurred()) goto out;
    double t = secs + frac / 16777216.0; /* UtcTime.timestamp() */
    double last_t = 0.0;
    if (!no_last) {
        PyObject *lt = PyObject_GetAttr(state, N_t);
        if (lt == NULL) goto out;
        last_t = PyFloat_AsDouble(lt);
        Py_DECREF(lt);
        if (last_t == -1.0 && PyErr_Occurred()) goto out;
    }
    PyObject *reason;
    const long long half = COUNTER_CYCLE / 2;
    if (no_last) {
        reason = R_first;
    } else if (t < last_t && ahead(last_st, st) < half) {
        /* the same stNum or one ahead with an older t: a replay (t only moves forward) */
        int same = st == last_st;
        if (add_event(events, counts, K_rejected, same ? R_replay : R_ahead_older_t, ref, now,
                      same ? PyUnicode_FromFormat("stNum %lld sqNum %lld with older t", st, sq)
                           : PyUnicode_FromFormat("stNum %lld -> %lld with older t", last_st, st),
                      Py_None) == 0)
            result = Py_True;
        goto out;
    } else if (st == last_st) {
        long long step = ahead(last_sq, sq);
        if (0 < step && step < half) {
            reason = R_retransmission;
        } else if (t > last_t) {
            if (add_event(events, counts, K_restart, R_sqnum_reset, ref, now,
                          PyUnicode_FromFormat("stNum %lld sqNum %lld -> %lld with newer t",
                                               st, last_sq, sq), Py_None))
                goto out;
            reason = R_new_state;
        } else if (sq == last_sq) {
            if (add_event(events, counts, K_rejected, R_duplicate, ref, now,
                          PyUnicode_FromFormat("stNum %lld sqNum %lld", st, sq), Py_None) == 0)
                result = Py_True;
            goto out;
        } else {
            if (add_event(events, counts, K_rejected, R_out_of_order, ref, now,
                          PyUnicode_FromFormat("sqNum %lld after %lld", sq, last_sq),
                          Py_None) == 0)
                result = Py_True;
            goto out;
        }
    } else if (ahead(last_st, st) < half) {
        if (ahead(last_st, st) > 1 &&
            add_event(events, counts, K_missed, R_stnum_gap, ref, now,
                      PyUnicode_FromFormat("stNum %lld -> %lld", last_st, st), Py_None))
            goto out;
        reason = R_new_state;
    } else if (t > last_t) {
        if (add_event(events, counts, K_restart, R_stnum_reset, ref, now,
                      PyUnicode_FromFormat("stNum %lld -> %lld", last_st, st), Py_None))
            goto out;
        reason = R_new_state;
    } else {
        if (add_event(events, counts, K_rejected, R_replay, ref, now,
                      PyUnicode_FromFormat("stNum %lld after %lld with no newer t", st, last_st),
                      Py_None) == 0)
            result = Py_True;
        goto out;
    }
    PyObject *values[4] = {PyLong_FromLongLong(st), PyLong_FromLongLong(sq), PyFloat_FromDouble(t),
                           PyFloat_FromDouble(now + (double)tal / 1000.0)};
    PyObject *names[4] = {N_st_num, N_sq_num, N_t, N_deadline};
    int failed = 0;
    for (int i = 0; i < 4; i++) {
        if (!failed && (values[i] == NULL || PyObject_SetAttr(state, names[i], values[i])))
            failed = 1;
        Py_XDECREF(values[i]);
    }
    if (failed) goto out;
    if (!(stale = PyObject_GetAttr(state, N_stale))) goto out;
    int was_stale = PyObject_IsTrue(stale);
    if (was_stale < 0) goto out;
    if (was_stale && (PyObject_SetAttr(state, N_stale, Py_False) ||
                      add_event(events, counts, K_recovered, R_after_stale, ref, now, NO_DETAIL,
                                Py_None)))
        goto out;
    if (add_event(events, counts, K_accepted, reason, ref, now, NO_DETAIL, message) == 0)
        result = Py_True;
out:
    Py_XDECREF(ref); Py_XDECREF(state); Py_XDECREF(config);
    Py_XDECREF(detail_obj); Py_XDECREF(tobj); Py_XDECREF(stale);
    Py_XINCREF(result);
    return result;
}

/* configure_from(configuration): ied/_accel.py's configuration, called on the first call
 * that needs what it hands over (HANDED). */
static PyObject *configure_from(PyObject *self, PyObject *source) {
    if (!PyCallable_Check(source)) {
        PyErr_SetString(PyExc_TypeError, "configure_from needs a callable");
        return NULL;
    }
    Py_XSETREF(configuration, Py_NewRef(source));
    configured = 0;
    Py_RETURN_NONE;
}

/* FIELDS: {type name: its field names in order} of LAYOUTS; NULL with an exception set. */
static PyObject *fields_by_type(void) {
    PyObject *by_type = PyDict_New();
    for (size_t i = 0; by_type != NULL && i < sizeof LAYOUTS / sizeof *LAYOUTS; i++) {
        Py_ssize_t n = 0;
        while (LAYOUTS[i].fields[n] != NULL) n++;
        PyObject *names = PyTuple_New(n);
        for (Py_ssize_t k = 0; names != NULL && k < n; k++) {
            PyObject *name = PyUnicode_InternFromString(LAYOUTS[i].fields[k]);
            if (name == NULL) Py_CLEAR(names);
            else PyTuple_SET_ITEM(names, k, name);
        }
        if (names == NULL || PyDict_SetItemString(by_type, LAYOUTS[i].type, names)) {
            Py_XDECREF(names);
            Py_CLEAR(by_type);
        } else {
            Py_DECREF(names);
        }
    }
    return by_type;
}

static PyMethodDef methods[] = {
    {"configure_from", configure_from, METH_O,
     "Hand over ied._accel.configuration, called on first use."},
    {"decode_apdu", decode_apdu, METH_VARARGS, "A GoosePdu, or None to use the reference."},
    {"decode_frame", decode_frame, METH_O, "A GooseFrame, or None to use the reference."},
    {"encode_apdu", encode_apdu, METH_O, "The goosePdu TLV, or None to use the reference."},
    {"decode_sv_apdu", decode_sv_apdu, METH_VARARGS, "SvAsdus, or None to use the reference."},
    {"decode_sv_frame", decode_sv_frame, METH_O, "An SvFrame, or None to use the reference."},
    {"sv_supervise", sv_supervise, METH_VARARGS, "SvSubscriber.supervise, in C: True."},
    {"ring_recv", ring_recv, METH_VARARGS, "The next frame of a TPACKET_V2 ring."},
    {"ring_recv_before", ring_recv_before, METH_VARARGS,
     "A ring's next frame that arrived before another ring's next."},
    {"rest_taker", rest_taker, METH_VARARGS, "A relay's at-rest sample taker, for ring_recv."},
    {"send_many", send_many, METH_VARARGS, "Frames on a packet socket with one sendmmsg."},
    {"fleet_clock", fleet_clock, METH_VARARGS, "A relay's fleet clock, as FleetClock."},
    {"goose_supervise", goose_supervise, METH_VARARGS,
     "GooseSubscriber.supervise, in C: True, or None to use the reference."},
    {"encode_frame", encode_frame, METH_VARARGS, "A whole frame, or None to use the reference."},
    {"encode_fields", encode_fields, METH_VARARGS,
     "encode_frame of GoosePdu(*fields), or None to use the reference."},
    {"utc_from_timestamp", utc_from_timestamp, METH_O,
     "UtcTime.from_timestamp(ts) (quality 0x0A)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_fastgoose", NULL, -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__fastgoose(void) {
    /* Interned names: Data.type values are compared by identity with these. */
    S_boolean = PyUnicode_InternFromString("boolean");
    S_integer = PyUnicode_InternFromString("integer");
    S_unsigned = PyUnicode_InternFromString("unsigned");
    S_float32 = PyUnicode_InternFromString("float32");
    S_float64 = PyUnicode_InternFromString("float64");
    S_structure = PyUnicode_InternFromString("structure");
    S_array = PyUnicode_InternFromString("array");
    S_bitstring = PyUnicode_InternFromString("bit-string");
    S_octet = PyUnicode_InternFromString("octet-string");
    S_visible = PyUnicode_InternFromString("visible-string");
    S_utc = PyUnicode_InternFromString("utc-time");
    N_sv_id = PyUnicode_InternFromString("sv_id");
    N_smp_cnt = PyUnicode_InternFromString("smp_cnt");
    N_conf_rev = PyUnicode_InternFromString("conf_rev");
    N_smp_rate = PyUnicode_InternFromString("smp_rate");
    N_config = PyUnicode_InternFromString("config");
    N_loss_timeout = PyUnicode_InternFromString("loss_timeout");
    N_deadline = PyUnicode_InternFromString("deadline");
    N_stale = PyUnicode_InternFromString("stale");
    S_empty = PyUnicode_InternFromString("");
    N_pickup_a = PyUnicode_InternFromString("pickup_a");
    N_channel = PyUnicode_InternFromString("channel");
    N_rate = PyUnicode_InternFromString("rate");
    N_clock_rate = PyUnicode_InternFromString("clock_rate");
    N_samples_seen = PyUnicode_InternFromString("count");
    N_last = PyUnicode_InternFromString("last_smp_cnt");
    N_time = PyUnicode_InternFromString("time");
    N_current = PyUnicode_InternFromString("current");
    N_unsynced = PyUnicode_InternFromString("unsynced");
    N_mark = PyUnicode_InternFromString("mark");
    N_now = PyUnicode_InternFromString("now");
    N_gocb_ref = PyUnicode_InternFromString("gocb_ref");
    N_dat_set = PyUnicode_InternFromString("dat_set");
    N_t = PyUnicode_InternFromString("t");
    N_st_num = PyUnicode_InternFromString("st_num");
    N_sq_num = PyUnicode_InternFromString("sq_num");
    N_simulation = PyUnicode_InternFromString("simulation");
    N_tal = PyUnicode_InternFromString("time_allowed_to_live");
    N_num_entries = PyUnicode_InternFromString("num_entries");
    N_entries = PyUnicode_InternFromString("num_dat_set_entries");
    N_refresh = PyUnicode_InternFromString("refresh");
    N_view = PyUnicode_InternFromString("view");
    if (PyType_Ready(&RestTakerType) < 0) return NULL;
    if (PyType_Ready(&FleetTimeType) < 0) return NULL;
    PyObject *fields = fields_by_type(), *mod = fields ? PyModule_Create(&module) : NULL;
    if (mod == NULL || PyModule_AddObjectRef(mod, "FIELDS", fields)) {
        Py_XDECREF(fields);
        Py_XDECREF(mod);
        return NULL;
    }
    PduFields = Py_NewRef(PyDict_GetItemString(fields, "GoosePdu"));
    AsduFields = Py_NewRef(PyDict_GetItemString(fields, "SvAsdu"));
    Py_DECREF(fields);
    return mod;
}
