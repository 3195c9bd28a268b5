"""The tile's height at one time, its rows transformed only when read.

The tile's real inverse FFT (:meth:`~shipwake_cli.physics.ocean.OceanTile.transform`)
is two passes: complex transforms down the N columns of the half-plane spectrum,
then a real transform along each row. A row of the result depends only on that
row of the first pass, so the spray's landing test, which reads a few hundred
rows near each hull, needs the first pass whole and the second pass only at
those rows. :class:`HeightRows` holds the first pass and transforms the rows
read, the first time each is read. Each value is the same bits as the whole
2-D transform's (pocketfft does the 2-D transform as these two passes, with
the same plans and no scaling; tested).
"""

from __future__ import annotations

import numpy as np
import scipy.fft


def column_pass(spectrum: np.ndarray, workers: int = 1, overwrite: bool = False) -> np.ndarray:
    """The first pass of the tile's inverse transform: (N, N/2 + 1) complex64, unscaled;
    ``overwrite``: in ``spectrum``'s memory (the same bits)."""
    return scipy.fft.ifft(spectrum, axis=0, norm="forward", workers=workers, overwrite_x=overwrite)


class HeightRows:
    """The tile's height at one time, row by row on demand.

    columns : :func:`column_pass` of the height's spectrum, (N, N/2 + 1) complex64;
    cells : N. The values of rows not read yet are never allocated in memory
    (``np.empty``'s pages are touched by the rows written).
    """

    def __init__(self, columns: np.ndarray | None, cells: int) -> None:
        self._columns = columns
        self._cells = cells
        self._values = np.empty((cells, cells), np.float32)
        self._done = np.zeros(cells, bool)

    @classmethod
    def whole(cls, height_m: np.ndarray) -> HeightRows:
        """Rows already transformed: the whole tile (N, N) float32."""
        rows = cls(None, height_m.shape[0])
        rows._values = height_m
        rows._done[:] = True
        return rows

    def rows(self, wanted: np.ndarray) -> np.ndarray:
        """The tile with at least rows ``wanted`` (any int array) transformed: (N, N)
        float32, whose other rows are not to be read."""
        mark = np.zeros(self._cells, bool)
        mark[wanted] = True
        missing = np.flatnonzero(mark & ~self._done)
        if len(missing):
            assert self._columns is not None
            self._values[missing] = scipy.fft.irfft(
                self._columns[missing], n=self._cells, axis=-1, norm="forward", workers=1
            )
            self._done[missing] = True
        return self._values

    def at(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """The height at tile cells (rows[k], cols[k]): (n,) float32."""
        return self.rows(rows)[rows, cols]
