"""IEC 62351-6 authentication of GOOSE and Sampled Values: an HMAC-SHA256 tag in a security
extension after the APDU, keys per control block with rotation; pure, time passed in.
docs/security.md says which parts of the layout are the standard's and which are ours."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "mac": ("HMAC_SHA256", "HMAC_SHA256_128", "MacAlgorithm", "algorithm_named"),
    "keys": ("Key", "KeyRing", "KeyStore", "dump_keystore", "load_keystore", "parse_keystore"),
    "provision": ("derived_secret", "provision_keystore", "rotation"),
    "streams": ("requiring", "signing_ring", "stream_name"),
    "extension": ("EXTENSION_LENGTH_MASK", "authenticate", "extension_length", "sign",
                  "sign_current", "sign_if_keyed", "verify"),
})
