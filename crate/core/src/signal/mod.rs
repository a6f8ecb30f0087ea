//! Signal processing shared by the ISO code: FFT helpers, windows, Welch spectra.
