"""Golden GOOSE and SV frames, written out by hand from IEC 61850-8-1 (IECGoosePdu, the
Annex C header, the MMS Data tags) and IEC 61850-9-2 / 9-2LE, with the values they carry.
They are not produced by our encoder; tests compare both our decoder and our encoder with
them, and tests/interop puts them through tshark too."""

from __future__ import annotations

from dataclasses import replace

from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import GoosePdu
from ied.sv.pdu import SvAsdu


def hexbytes(*parts: str) -> bytes:
    return bytes.fromhex("".join(parts))


# The golden frames below were written from the standard's rules, not produced by our
# encoder. Each was checked once with tshark 4.0.17 (written to a pcap with PcapWriter,
# read back with `tshark -r F -V` and `-T json -x`): tshark decodes every field to the
# values expected here. Its only gaps are its own: it prints a 9-octet floating-point as raw
# octets and an mMSString as ASCII (the raw octets are C3 A9).

# G1: untagged, three Data types, every length short form.
G1 = hexbytes(
    "010ccd010001", "001a2b3c4d5e", "88b8",      # dst (GOOSE multicast), src, EtherType
    "0001", "0057", "0000", "0000",              # APPID 1, Length 87 = 8 + 79, Reserved1/2
    "614d",                                      # goosePdu [APPLICATION 1], 77 octets
    "800e", b"LD/LLN0$GO$gcb".hex(),             # gocbRef [0]
    "810207d0",                                  # timeAllowedtoLive [1] 2000 ms
    "820a", b"LD/LLN0$ds".hex(),                 # datSet [2]
    "8303", b"gcb".hex(),                        # goID [3]
    "8408", "5f5e1000", "800000", "0a",          # t [4]: 1600000000 s, 0.5 s, quality 0x0A
    "850101", "860100", "870100",                # stNum 1, sqNum 0, simulation FALSE
    "880101", "890100", "8a0103",                # confRev 1, ndsCom FALSE, 3 entries
    "ab0a",                                      # allData [11], 10 octets
    "8301ff",                                    # boolean TRUE
    "84020680",                                  # bit-string '10' (Dbpos on), 6 unused bits
    "850180",                                    # integer -128 (one octet)
)
G1_PDU = GoosePdu(
    gocb_ref="LD/LLN0$GO$gcb", time_allowed_to_live=2000, dat_set="LD/LLN0$ds",
    t=UtcTime(1600000000, 0x800000, 0x0A), st_num=1, sq_num=0, conf_rev=1,
    all_data=(Data("boolean", True), Data("bit-string", BitString("10")), Data("integer", -128)),
    go_id="gcb", num_dat_set_entries=3,
)

# G2: 802.1Q tagged, simulation (S-bit and PDU field), ndsCom, no goID, long-form PDU length,
# counters that need a leading zero, and every Data type.
G2 = hexbytes(
    "010ccd010002", "001a2b3c4d5e",
    "8100", "800a",                              # 802.1Q: PCP 4, DEI 0, VID 10
    "88b8", "1001", "00b0",                      # APPID 0x1001, Length 176 = 8 + 168
    "8000", "0000",                              # Reserved1: simulation bit (bit 15) set
    "6181a5",                                    # goosePdu, long form: 165 octets
    "800f", b"SIM/LLN0$GO$all".hex(),
    "810104",                                    # TAL 4 ms
    "820e", b"SIM/LLN0$dsAll".hex(),             # no goID: it is OPTIONAL
    "8408", "5f5e1000", "000000", "00",
    "85020080",                                  # stNum 128: 0x80 needs a leading zero
    "860500ffffffff",                            # sqNum 2^32 - 1
    "8701ff",                                    # simulation TRUE
    "8803010000",                                # confRev 65536
    "8901ff",                                    # ndsCom TRUE
    "8a010d",                                    # 13 entries
    "ab5c",                                      # allData, 92 octets
    "a212",                                      #  1 structure, 18 octets:
    "830100",                                    #    boolean FALSE
    "8403034000",                                #    bit-string '0100000000000' (13 bits)
    "9108", "5f5e1000", "400000", "0a",          #    utc-time, .25 s
    "a10a", "850101", "8501ff", "85020100",      #  2 array of integer 1, -1, 256
    "860200ff",                                  #  3 unsigned 255
    "870508", "3fc00000",                        #  4 floating-point: width 8, 1.5
    "87090b", "c002000000000000",                #  5 floating-point: width 11, -2.25
    "880480ff0259",                              #  6 real: base 2, E = -1, M = 601: 300.5
    "8902dead",                                  #  7 octet-string
    "8a02", b"ok".hex(),                         #  8 visible-string
    "8c060036ee800001",                          #  9 binary-time: 01:00, day 1
    "8d012a",                                    # 10 bcd 42
    "8e0205a0",                                  # 11 booleanArray '101', 5 unused bits
    "8f0328ca22",                                # 12 objId 1.0.9506 (40 + 0; 9506 = 74*128 + 34)
    "9002c3a9",                                  # 13 mMSString 'é' in UTF-8
)
G2_PDU = GoosePdu(
    gocb_ref="SIM/LLN0$GO$all", time_allowed_to_live=4, dat_set="SIM/LLN0$dsAll",
    t=UtcTime(1600000000, 0, 0), st_num=128, sq_num=2**32 - 1, conf_rev=65536,
    all_data=(
        Data("structure", (Data("boolean", False), Data("bit-string", BitString("0100000000000")),
                           Data("utc-time", UtcTime(1600000000, 0x400000, 0x0A)))),
        Data("array", (Data("integer", 1), Data("integer", -1), Data("integer", 256))),
        Data("unsigned", 255),
        Data("float32", 1.5),
        Data("float64", -2.25),
        Data("real", 300.5),
        Data("octet-string", b"\xde\xad"),
        Data("visible-string", "ok"),
        Data("binary-time", bytes.fromhex("0036ee800001")),
        Data("bcd", 42),
        Data("booleanArray", BitString("101")),
        Data("objId", (1, 0, 9506)),
        Data("mMSString", "é"),
    ),
    simulation=True, nds_com=True, num_dat_set_entries=13,
)

# G3: G1's content as a lenient sender might put it: non-minimal long-form lengths, padded
# integers, a sign-extended integer and a 6-octet Ethernet trailer after Length.
G3 = hexbytes(
    "010ccd010001", "001a2b3c4d5e", "88b8",
    "0001", "0062", "0000", "0000",              # Length 98
    "6158",
    "80810e", b"LD/LLN0$GO$gcb".hex(),           # 81 0E: long form where short would do
    "8104000007d0",                              # TAL padded to 4 octets
    "820a", b"LD/LLN0$ds".hex(),
    "8303", b"gcb".hex(),
    "8408", "5f5e1000", "800000", "0a",
    "850400000001", "86020000",                  # stNum, sqNum padded
    "870100", "880101", "890100",
    "8a020003",                                  # numDatSetEntries padded
    "ab82000b",                                  # allData: two-octet long form
    "8301ff", "84020680",
    "8502ff80",                                  # integer -128, sign-extended
    "deadbeef0000",                              # trailer: not part of the APDU
)


# Written from 9-2 / 9-2LE, not produced by our encoder; checked once with tshark 4.0.17
# (`tshark -r F -V`, and `-o sv.decode_data_as_phsmeas:TRUE -T json` for the values and
# qualities): every field decodes to the values expected here.

# S1: one 9-2LE ASDU, priority-tagged (VID 0), 8 channels of INT32 value + quality.
S1 = hexbytes(
    "010ccd040001", "001a2b3c4d5f",
    "8100", "8000",                               # 802.1Q: PCP 4, VID 0
    "88ba", "4000", "0066", "0000", "0000",       # APPID 0x4000, Length 102 = 8 + 94
    "605c",                                       # savPdu [APPLICATION 0], 92 octets
    "800101",                                     # noASDU 1
    "a257",                                       # seqASDU [2]
    "3055",                                       # ASDU (SEQUENCE), 85 octets
    "8004", b"MU01".hex(),                        # svID
    "82020bb8",                                   # smpCnt 3000 (2 octets, fixed)
    "830400000001",                               # confRev 1 (4 octets, fixed)
    "850102",                                     # smpSynch 2: global
    "8740",                                       # sample, 64 octets = 8 x (value, quality)
    "000003e8", "00000000",                       # IA 1000
    "fffffc18", "00000000",                       # IB -1000
    "00000000", "00000000",                       # IC 0
    "00000000", "00002000",                       # IN 0, derived
    "000186a0", "00000000",                       # VA 100000
    "fffe7960", "00000000",                       # VB -100000
    "00000000", "00000001",                       # VC 0, validity invalid
    "00000000", "00002000",                       # VN 0, derived
)
S1_ASDU = SvAsdu(
    sv_id="MU01", smp_cnt=3000, conf_rev=1, smp_synch=2,
    samples=((1000, 0), (-1000, 0), (0, 0), (0, 0x2000), (100000, 0), (-100000, 0), (0, 1),
             (0, 0x2000)),
)

# S2: untagged, noASDU 2, every optional ASDU field (datSet, refrTm, smpRate, smpMod).
_S2_ASDU = ("302f", "800141", "810144", "8202{cnt}", "830400000002",
            "8408", "5f5e1000", "000000", "0a",   # refrTm
            "850100", "86020050",                 # smpSynch none, smpRate 80
            "8708", "{value}", "00000000",        # one channel
            "88020000")                           # smpMod 0: samples per nominal period
S2 = hexbytes(
    "010ccd040002", "001a2b3c4d5f", "88ba",
    "4001", "0071", "0000", "0000",              # Length 113 = 8 + 105
    "6067", "800102", "a262",
    *(p.format(cnt="0000", value="0000000a") for p in _S2_ASDU),
    *(p.format(cnt="0001", value="0000000b") for p in _S2_ASDU),
)
_S2_BASE = SvAsdu(sv_id="A", smp_cnt=0, conf_rev=2, smp_synch=0, samples=((10, 0),),
                  dat_set="D", refr_tm=UtcTime(1600000000, 0, 0x0A), smp_rate=80, smp_mod=0)
S2_ASDUS = (_S2_BASE, replace(_S2_BASE, smp_cnt=1, samples=((11, 0),)))
