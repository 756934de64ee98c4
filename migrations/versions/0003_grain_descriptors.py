"""grains gain the Sand Atlas descriptors: flatness, elongation, sphericity, convexity

Nullable: grains catalogued before have no value (their meshes are not re-measured here).

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-18
"""

from alembic import op
import sqlalchemy as sa


revision = '0003'
down_revision = '0002'
branch_labels = None
depends_on = None

COLUMNS = ('flatness', 'elongation', 'sphericity', 'convexity')


def upgrade() -> None:
    with op.batch_alter_table('grains') as batch:
        for name in COLUMNS:
            batch.add_column(sa.Column(name, sa.Float(), nullable=True))
    op.create_index('ix_grains_convexity', 'grains', ['convexity'], unique=False)


def downgrade() -> None:
    op.drop_index('ix_grains_convexity', table_name='grains')
    with op.batch_alter_table('grains') as batch:
        for name in reversed(COLUMNS):
            batch.drop_column(name)
