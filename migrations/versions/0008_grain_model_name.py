"""grains gain model_name (the registry name of the model that made them) and indexes for one model's
grains; on PostgreSQL the D and sample-bucket indexes also carry the Sand Atlas descriptors, so that
GET /stats reads no table row

Nullable: grains stored before have no name (they keep their model_version).

Revision ID: 0008
Revises: 0007
Create Date: 2026-12-25
"""

from alembic import op
import sqlalchemy as sa


revision = '0008'
down_revision = '0007'
branch_labels = None
depends_on = None

#: sandgen.catalog.models.COVERED at the time of this revision
COVERED = ['c', 'f', 'e', 'flatness', 'elongation', 'sphericity', 'convexity']
BEFORE = ['c', 'f', 'e']  # what ix_grains_d and ix_grains_sample_d carried before it
WIDENED = {'ix_grains_d': ['d', 'id'], 'ix_grains_sample_d': ['sample_bucket', 'd']}


def _include(include: list[str]) -> None:
    """PostgreSQL: rebuild the D and sample-bucket indexes with these INCLUDE columns (SQLite has none)."""
    if op.get_bind().dialect.name != 'postgresql':
        return
    for name, columns in WIDENED.items():
        op.drop_index(name, table_name='grains')
        op.create_index(name, 'grains', columns, unique=False, postgresql_include=include)


def upgrade() -> None:
    with op.batch_alter_table('grains') as batch:
        batch.add_column(sa.Column('model_name', sa.String(length=128), nullable=True))
    op.create_index('ix_grains_model_name_d', 'grains', ['model_name', 'd', 'id'], unique=False,
                    postgresql_include=COVERED)
    op.create_index('ix_grains_model_name_sample_d', 'grains', ['model_name', 'sample_bucket', 'd'], unique=False,
                    postgresql_include=COVERED)
    _include(COVERED)


def downgrade() -> None:
    _include(BEFORE)
    op.drop_index('ix_grains_model_name_sample_d', table_name='grains')
    op.drop_index('ix_grains_model_name_d', table_name='grains')
    with op.batch_alter_table('grains') as batch:
        batch.drop_column('model_name')
